// The demo-walk figure, the stability benchmark's traces and `naoloop bag plot`: time series drawn
// by the project's plotting library (common/platform/plot), written as PNG.
#pragma once

#include "platform/plot/plot.h"
#include "platform/plot/time_series.h"

namespace naoloop::cli {

using plot::draw_time_series;
using plot::PlotMark;
using plot::PlotPanel;
using plot::PlotSeries;
using plot::write_png;

}  // namespace naoloop::cli
