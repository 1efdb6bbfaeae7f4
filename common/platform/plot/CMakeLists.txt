# The plotting library every picture of the project is drawn with (OpenCV, no DDS, no system code).
naoloop_library(naoloop_plot
  SOURCES plot.cpp time_series.cpp spl_field.cpp
  PUBLIC_LIBS ${OpenCV_LIBS})
