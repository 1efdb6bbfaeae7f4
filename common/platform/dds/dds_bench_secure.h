// bench-dds --secure: the same rows with DDS Security on (the team rules of common/platform/security; a run
// PKI with one station identity at both ends of the project's path), merged into the plain rows:
//   secure_us         {p50, p99, max} of the project's path with security on
//   secure_ratio_p50  secure p50 / plain project p50 (and secure_ratio_p99)
//   secure_mb_s       the secure path's burst throughput
// The raw path stays without security in both runs (its figures in the secure run are not kept).
#pragma once

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace naoloop::dds {

inline void merge_secure_rows(nlohmann::ordered_json& rows, const nlohmann::ordered_json& secure_rows) {
  for (auto& row : rows) {
    const nlohmann::ordered_json* match = nullptr;
    for (const auto& s : secure_rows) {
      if (s.at("type") == row.at("type") && s.at("transport") == row.at("transport")) match = &s;
    }
    if (match == nullptr) continue;  // a transport not run with security
    // Copies: inserting into an ordered_json moves its elements.
    const nlohmann::ordered_json plain = row.at("project_us");
    const nlohmann::ordered_json secure = match->at("project_us");
    auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
    row["secure_us"] = secure;
    row["secure_ratio_p50"] = ratio(secure.at("p50").get<double>(), plain.at("p50").get<double>());
    row["secure_ratio_p99"] = ratio(secure.at("p99").get<double>(), plain.at("p99").get<double>());
    row["secure_received"] = match->at("project_received");
    row["secure_mb_s"] = match->at("throughput").at("project_mb_s");
  }
}

inline void print_secure_table(const nlohmann::ordered_json& rows) {
  std::cout << "\nDDS Security (project path; samples and offsets encrypted, state and images signed)\n"
            << std::left << std::setw(22) << "type" << std::setw(4) << "tr" << std::right << std::setw(9)
            << "bytes"
            << "   plain us p50  secure p50   ratio   plain p99  secure p99   ratio"
            << "   MB/s plain  secure\n"
            << std::fixed;
  for (const auto& r : rows) {
    if (!r.contains("secure_us")) continue;
    std::cout << std::left << std::setw(22) << r.at("type").get<std::string>() << std::setw(4)
              << r.at("transport").get<std::string>() << std::right << std::setw(9)
              << r.at("bytes").get<std::uint64_t>() << std::setprecision(0) << std::setw(15)
              << r.at("project_us").at("p50").get<double>() << std::setw(12)
              << r.at("secure_us").at("p50").get<double>() << std::setprecision(2) << std::setw(8)
              << r.at("secure_ratio_p50").get<double>() << std::setprecision(0) << std::setw(12)
              << r.at("project_us").at("p99").get<double>() << std::setw(12)
              << r.at("secure_us").at("p99").get<double>() << std::setprecision(2) << std::setw(8)
              << r.at("secure_ratio_p99").get<double>() << std::setprecision(1) << std::setw(13)
              << r.at("throughput").at("project_mb_s").get<double>() << std::setw(8)
              << r.at("secure_mb_s").get<double>() << "\n";
  }
}

}  // namespace naoloop::dds
