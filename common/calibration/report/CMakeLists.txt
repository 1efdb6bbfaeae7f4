# The calibration report: HTML page and PNG figures of a calibration (no DDS).
naoloop_library(naoloop_report
  SOURCES calibration_report.cpp report_figures.cpp report_plots.cpp wear_plot.cpp
  PUBLIC_LIBS naoloop_calibration naoloop_offsets naoloop_plot ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE_LIBS naoloop_vision)
