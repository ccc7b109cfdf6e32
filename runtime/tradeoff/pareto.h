// The Pareto front of (time, error) pairs, both minimized.
#pragma once

#include <cstddef>
#include <vector>

namespace lobe::tradeoff {

struct Cost {
    double time = 0;
    double error = 0;
};

// on_front[i]: no other point j has time_j <= time_i and error_j <= error_i with at least one strictly
// less. Ties: points with equal time and equal error do not dominate each other, so exact duplicates are
// all on the front or all off it; a point with equal time and larger error (or equal error and larger time)
// is off. A point with a NaN or infinite coordinate is never on the front and dominates nothing. The result
// depends only on the values, not on the order of the points.
std::vector<bool> pareto_front(const std::vector<Cost>& points);

// The indices of the front's points in plotting order: time ascending (so error descending), equal points
// by index. Drawn as a step line, it is the best error reachable within a time budget.
std::vector<size_t> front_order(const std::vector<Cost>& points, const std::vector<bool>& on_front);

} // namespace lobe::tradeoff
