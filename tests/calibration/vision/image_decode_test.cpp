// The strict decoder (common/calibration/vision/image_decode.h): whole images come out as OpenCV's imdecode
// gives them (the pixels compared, for every kind of PNG and JPEG it converts), damaged ones not at all.
#include "calibration/vision/image_decode.h"

#include <gtest/gtest.h>

// clang-format off
#include <cstdio>  // jpeglib.h needs FILE and size_t declared first
#include <jpeglib.h>
// clang-format on
#include <png.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "platform/util/input_error.h"
#include "support/damaged_images.h"

namespace naoloop::vision {
namespace {

using test::ImageBytes;

cv::Mat opencv_decode(const ImageBytes& bytes) {
  return cv::imdecode(bytes, cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
}

void expect_as_opencv(const ImageBytes& bytes, const std::string& what) {
  const cv::Mat expected = opencv_decode(bytes);
  ASSERT_FALSE(expected.empty()) << what;
  const cv::Mat decoded = decode_image_bytes(bytes, what);
  ASSERT_EQ(decoded.type(), CV_8UC3) << what;
  ASSERT_EQ(decoded.size(), expected.size()) << what;
  EXPECT_EQ(cv::norm(decoded, expected, cv::NORM_INF), 0.0) << what;
}

// A PNG written by libpng itself, for the kinds OpenCV does not write: palette (with transparency),
// grey with alpha, 1-bit grey, interlaced. `samples` holds the rows as the colour type lays them out.
ImageBytes libpng_encode(int width, int height, int depth, int color_type, bool interlaced,
                         const std::vector<std::uint8_t>& samples, int row_bytes) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  ImageBytes out;
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, std::size_t n) {
        auto* o = static_cast<ImageBytes*>(png_get_io_ptr(p));
        o->insert(o->end(), data, data + n);
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), depth,
               color_type, interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(16);
  std::vector<png_byte> alpha(16);
  if (color_type == PNG_COLOR_TYPE_PALETTE) {
    for (int i = 0; i < 16; ++i) {
      palette[static_cast<std::size_t>(i)] = {
          static_cast<png_byte>(i * 16), static_cast<png_byte>(255 - i * 8), static_cast<png_byte>(i * 5)};
      alpha[static_cast<std::size_t>(i)] = static_cast<png_byte>(i * 17);
    }
    png_set_PLTE(png, info, palette.data(), 16);
    png_set_tRNS(png, info, alpha.data(), 16, nullptr);
  }
  png_write_info(png, info);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(samples.data()) + y * row_bytes;
  }
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

// A JPEG written by libjpeg itself: 4:4:4 colour, and Adobe CMYK (which OpenCV does not write).
ImageBytes libjpeg_encode(int width, int height, int components, J_COLOR_SPACE color_space,
                          const std::vector<std::uint8_t>& samples, bool full_chroma) {
  jpeg_compress_struct cinfo;
  jpeg_error_mgr errors;
  cinfo.err = jpeg_std_error(&errors);
  jpeg_create_compress(&cinfo);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&cinfo, &buffer, &size);
  cinfo.image_width = static_cast<JDIMENSION>(width);
  cinfo.image_height = static_cast<JDIMENSION>(height);
  cinfo.input_components = components;
  cinfo.in_color_space = color_space;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, 90, TRUE);
  if (full_chroma) {
    for (int c = 0; c < cinfo.num_components; ++c)
      cinfo.comp_info[c].h_samp_factor = cinfo.comp_info[c].v_samp_factor = 1;
  }
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(samples.data()) +
                   cinfo.next_scanline * static_cast<unsigned>(width * components);
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  ImageBytes out(buffer, buffer + size);
  std::free(buffer);
  return out;
}

std::vector<std::uint8_t> pattern(int width, int height, int channels, int modulo = 256) {
  std::vector<std::uint8_t> v(static_cast<std::size_t>(width * height * channels));
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = static_cast<std::uint8_t>((i * 7 + i / 13) % static_cast<std::size_t>(modulo));
  return v;
}

TEST(ImageDecode, WholeJpegsDecodeToOpenCvsPixels) {
  const cv::Mat bgr = test::textured_image();
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  expect_as_opencv(test::encode(bgr, ".jpg"), "baseline 4:2:0");
  expect_as_opencv(test::encode(gray, ".jpg"), "grey");
  expect_as_opencv(test::encode(bgr, ".jpg", {cv::IMWRITE_JPEG_PROGRESSIVE, 1}), "progressive");
  expect_as_opencv(test::encode(bgr, ".jpg", {cv::IMWRITE_JPEG_OPTIMIZE, 1}), "optimised Huffman tables");
  expect_as_opencv(test::encode(bgr, ".jpg", {cv::IMWRITE_JPEG_RST_INTERVAL, 3}), "restart markers");
  expect_as_opencv(test::encode(bgr(cv::Rect(0, 0, 157, 101)), ".jpg"), "odd size");
  expect_as_opencv(libjpeg_encode(40, 30, 3, JCS_RGB, pattern(40, 30, 3), true), "4:4:4");
  expect_as_opencv(libjpeg_encode(40, 30, 4, JCS_CMYK, pattern(40, 30, 4), false), "Adobe CMYK");
}

TEST(ImageDecode, OpenCvsSamplePhotographsDecodeToOpenCvsPixels) {
  const std::string dir = "/usr/share/doc/opencv-doc/examples/data/";
  if (!std::filesystem::exists(dir + "left01.jpg")) GTEST_SKIP() << "install opencv-doc for " << dir;
  for (const char* name : {"left01.jpg", "fruits.jpg", "baboon.jpg", "box.png", "chicky_512.png"}) {
    std::ifstream in(dir + name, std::ios::binary);
    if (!in) continue;
    const ImageBytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    expect_as_opencv(bytes, name);
  }
}

TEST(ImageDecode, WholePngsDecodeToOpenCvsPixels) {
  const cv::Mat bgr = test::textured_image();
  cv::Mat gray;
  cv::Mat bgra;
  cv::Mat bgr16;
  cv::Mat gray16;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  for (int r = 0; r < bgra.rows; ++r) bgra.at<cv::Vec4b>(r, r % bgra.cols)[3] = 7;
  bgr.convertTo(bgr16, CV_16U, 257.0, 3.0);
  gray.convertTo(gray16, CV_16U, 250.0, 11.0);
  expect_as_opencv(test::encode(bgr, ".png"), "BGR");
  expect_as_opencv(test::encode(gray, ".png"), "grey");
  expect_as_opencv(test::encode(bgra, ".png"), "BGRA");
  expect_as_opencv(test::encode(bgr16, ".png"), "16-bit BGR");
  expect_as_opencv(test::encode(gray16, ".png"), "16-bit grey");
  expect_as_opencv(test::encode(gray, ".png", {cv::IMWRITE_PNG_BILEVEL, 1}), "bilevel");
  expect_as_opencv(libpng_encode(33, 21, 4, PNG_COLOR_TYPE_PALETTE, false, pattern(33, 21, 1, 256), 17),
                   "4-bit palette with transparency");
  expect_as_opencv(libpng_encode(33, 21, 8, PNG_COLOR_TYPE_GRAY_ALPHA, false, pattern(33, 21, 2), 66),
                   "grey with alpha");
  expect_as_opencv(libpng_encode(33, 21, 2, PNG_COLOR_TYPE_GRAY, false, pattern(33, 21, 1), 9), "2-bit grey");
  expect_as_opencv(libpng_encode(33, 21, 8, PNG_COLOR_TYPE_RGB, true, pattern(33, 21, 3), 99),
                   "interlaced RGB");
}

std::string refusal(const ImageBytes& bytes) {
  try {
    decode_image_bytes(bytes, "image.bin");
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.source(), "image.bin");
    return e.what();
  }
  return "";
}

TEST(ImageDecode, DamageIsRefusedWithTheDecodersOwnMessage) {
  EXPECT_EQ(refusal(test::truncated_jpeg()), "image.bin: damaged JPEG: Premature end of JPEG file");
  EXPECT_EQ(refusal(test::jpeg_without_end_marker()), "image.bin: damaged JPEG: Premature end of JPEG file");
  EXPECT_EQ(refusal(test::jpeg_with_corrupt_scan()).rfind("image.bin: damaged JPEG: Corrupt JPEG data", 0),
            0u)
      << refusal(test::jpeg_with_corrupt_scan());
  EXPECT_EQ(refusal(test::truncated_png()),
            "image.bin: damaged PNG: the data ends before the image does (truncated)");
  EXPECT_EQ(refusal(test::png_with_bad_image_data_crc()), "image.bin: damaged PNG: IDAT: CRC error");
  EXPECT_EQ(refusal(test::png_with_bad_text_chunk_crc()), "image.bin: damaged PNG: tEXt: CRC error");
}

// Bytes after a whole image (after JPEG's end marker, after PNG's IEND) are not the image's and are
// not read; the image is whole.
TEST(ImageDecode, BytesAfterTheEndOfAWholeImageAreNotDamage) {
  for (ImageBytes bytes : {test::whole_jpeg(), test::whole_png()}) {
    const cv::Mat whole = decode_image_bytes(bytes, "whole");
    bytes.insert(bytes.end(), {0, 0, 0, 0});
    EXPECT_EQ(cv::norm(decode_image_bytes(bytes, "padded"), whole, cv::NORM_INF), 0.0);
  }
}

TEST(ImageDecode, AnImageOfAnotherFormatOrNoneIsRefusedBeforeDecoding) {
  EXPECT_NE(refusal(test::encode(test::textured_image(), ".bmp")).find("not a PNG or JPEG"),
            std::string::npos);
  EXPECT_NE(refusal({}).find("not a PNG or JPEG"), std::string::npos);
  EXPECT_EQ(image_format(nullptr, 0), ImageFormat::kUnknown);
}

}  // namespace
}  // namespace naoloop::vision
