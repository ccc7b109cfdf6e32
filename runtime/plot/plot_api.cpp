#include "runtime/plot/plot_api.h"

#include <span>
#include <stdexcept>

#include "runtime/image/image_path.h"
#include "runtime/io/atomic_write.h"
#include "runtime/plot/backend.h"

namespace lobe::plot {

std::optional<ChartFormat> chart_format(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".svg") return ChartFormat::Svg;
    if (ext == ".png") return ChartFormat::Png;
    return std::nullopt;
}

ChartFormat check_chart_path(const std::string& path) {
    if (auto f = chart_format(path)) return *f;
    const std::string ext = lower_extension(path);
    throw std::runtime_error(path + ": " +
                             (ext.empty() ? "no extension" : "unknown extension '" + ext + "'") +
                             ": a plot is written as .svg or .png");
}

std::string render_chart(const Chart& chart, ChartFormat format) {
    std::string out, error;
    if (!plot_backend().render(chart, format, out, error)) throw std::runtime_error(error);
    return out;
}

void write_chart(const std::string& path, const Chart& chart) {
    const std::string bytes = render_chart(chart, check_chart_path(path));
    std::string error;
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    if (!write_bytes_atomic(path, std::span<const unsigned char>(p, bytes.size()), &error))
        throw std::runtime_error(error);
}

} // namespace lobe::plot
