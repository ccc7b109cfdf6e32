#include "runtime/tradeoff/pareto.h"

#include <algorithm>
#include <cmath>

namespace lobe::tradeoff {

namespace {

bool usable(const Cost& c) {
    return std::isfinite(c.time) && std::isfinite(c.error);
}

bool dominates(const Cost& a, const Cost& b) {
    return a.time <= b.time && a.error <= b.error && (a.time < b.time || a.error < b.error);
}

} // namespace

std::vector<bool> pareto_front(const std::vector<Cost>& points) {
    // O(n^2): a sweep has tens of configurations, and this is the definition itself.
    std::vector<bool> front(points.size(), false);
    for (size_t i = 0; i < points.size(); ++i) {
        if (!usable(points[i])) continue;
        bool dominated = false;
        for (size_t j = 0; j < points.size() && !dominated; ++j)
            dominated = j != i && usable(points[j]) && dominates(points[j], points[i]);
        front[i] = !dominated;
    }
    return front;
}

std::vector<size_t> front_order(const std::vector<Cost>& points, const std::vector<bool>& on_front) {
    std::vector<size_t> order;
    for (size_t i = 0; i < points.size() && i < on_front.size(); ++i)
        if (on_front[i]) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (points[a].time != points[b].time) return points[a].time < points[b].time;
        return points[a].error < points[b].error;
    });
    return order;
}

} // namespace lobe::tradeoff
