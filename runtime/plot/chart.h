// A chart as plain data: what `lobe plot` draws, independent of how (runtime/plot/draw_cairo.cpp
// draws it with cairo, in the plot module). Coordinates are data coordinates; the drawing maps the
// box [x_min, x_max] × [y_min, y_max] onto the plot area (with equal scales on both axes when
// `equal_aspect`, as a polar plot needs).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lobe::plot {

using Rgb = std::array<double, 3>; // 0..1, sRGB as drawn

// A polyline; a non-finite coordinate breaks it.
struct ChartLine {
    std::string name; // in the legend when non-empty
    Rgb colour{0, 0, 0};
    double width = 1.8;  // in pixels of a 1:1 rendering
    bool dashed = false; // guides
    std::vector<std::array<double, 2>> points;
};

// A short label at a data position (polar plots' ring values and guide names).
struct ChartNote {
    double x = 0, y = 0;
    std::string text;
    Rgb colour{0.35, 0.35, 0.35};
};

struct Tick {
    double at = 0;
    std::string label;
};

// An image drawn into the plot area (the lit sphere): 8-bit sRGB, row 0 at the top.
struct ChartImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb; // width * height * 3
};

struct Chart {
    int width = 720, height = 540; // pixels (SVG: points)
    std::string title, subtitle;
    std::string x_label, y_label;
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
    bool equal_aspect = false;
    bool frame = true; // the axes box with x_ticks and y_ticks (off for polar plots and images)
    std::vector<Tick> x_ticks, y_ticks;
    std::vector<ChartLine> guides; // drawn first (under the curves)
    std::vector<ChartLine> curves;
    std::vector<ChartNote> notes;
    ChartImage image; // empty, or drawn over the whole plot area
};

enum class ChartFormat { Svg, Png };

} // namespace lobe::plot
