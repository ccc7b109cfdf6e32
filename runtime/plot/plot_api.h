// Drawing a chart to a file: SVG or PNG by the path's extension, encoded in memory by the plot
// backend (cairo), then written atomically (runtime/io/atomic_write.h): complete or absent.
#pragma once
#include <optional>
#include <string>

#include "runtime/plot/chart.h"

namespace lobe::plot {

// The format `path`'s extension asks for (.svg, .png; any case), or nullopt.
std::optional<ChartFormat> chart_format(const std::string& path);

// Throws std::runtime_error ("PATH: ...") for an extension that is neither .svg nor .png.
ChartFormat check_chart_path(const std::string& path);

// The file's bytes. Throws std::runtime_error with the backend's message.
std::string render_chart(const Chart& chart, ChartFormat format);

// render_chart, then the atomic write. Throws std::runtime_error.
void write_chart(const std::string& path, const Chart& chart);

} // namespace lobe::plot
