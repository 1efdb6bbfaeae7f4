# The calibration report: HTML page and PNG figures of a calibration (no DDS).
naoloop_library(naoloop_report
  SOURCES calibration_report.cpp report_figures.cpp report_plots.cpp
  PUBLIC_LIBS naoloop_calibration ${OpenCV_LIBS} Eigen3::Eigen)
