// The sweep's plot rasterized (the same geometry as write_svg, plot_layout.h) and written as an image.
#pragma once

#include "runtime/image/image_io.h"
#include "runtime/tradeoff/plot_layout.h"
#include "runtime/tradeoff/report.h"

#include <filesystem>
#include <string>
#include <vector>

namespace lobe::tradeoff {

struct PlotImage {
    ImageData image;     // linear float RGB (colours sRGB-decoded), white background
    bool labels = false; // whether the text (tick labels, axis titles, legend names, title) was drawn
};

// Lines, markers (filled discs; open rings for rmse 0), grid, ticks and the legend's swatches are drawn by
// lobe itself. Text needs a TrueType font (OIIO's render_text): options.font, or else the first found of
// DejaVuSans, LiberationSans and FreeSans under /usr/share/fonts/truetype; with none (or font "none") the
// plot is drawn without text and labels is false. The y axis title is written horizontally above the axis.
PlotImage render_plot(const Table& table, const std::vector<Series>& series, const PlotOptions& options = {});

// render_plot written through write_image (atomic; the extension picks the format, .png intended).
// Returns PlotImage::labels. Throws ImageError as write_image does.
bool write_plot_png(const Table& table, const std::vector<Series>& series, const std::filesystem::path& path,
                    const PlotOptions& options = {});

} // namespace lobe::tradeoff
