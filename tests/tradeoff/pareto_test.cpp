// The Pareto front on a fixed table with ties and duplicates.
#include "runtime/tradeoff/pareto.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace lobe::tradeoff {
namespace {

// (time, error) and whether the point is on the front, with the reason.
struct Case {
    Cost cost;
    bool front;
};
const double nan = std::nan(""), inf = INFINITY;
const std::vector<Case> table = {
    {{10, 0.5}, true},     // 0: fastest
    {{20, 0.2}, true},     // 1
    {{20, 0.3}, false},    // 2: same time as 1, larger error
    {{30, 0.2}, false},    // 3: same error as 1, slower
    {{40, 0.1}, true},     // 4: duplicate of 5: neither dominates the other
    {{40, 0.1}, true},     // 5
    {{50, 0.15}, false},   // 6: dominated by 4
    {{80, 0.01}, true},    // 7
    {{10, 0.6}, false},    // 8: same time as 0, larger error
    {{nan, 0.001}, false}, // 9: not finite: never on the front...
    {{100, inf}, false},   // 10
    {{5, nan}, false},     // 11: ...and dominates nothing (0 stays on)
    {{90, 0.01}, false},   // 12: same error as 7, slower
};

std::vector<Cost> costs() {
    std::vector<Cost> c;
    for (const Case& k : table) c.push_back(k.cost);
    return c;
}

TEST(Pareto, FixedTable) {
    std::vector<bool> front = pareto_front(costs());
    ASSERT_EQ(front.size(), table.size());
    for (size_t i = 0; i < table.size(); ++i) EXPECT_EQ(front[i], table[i].front) << "row " << i;
}

TEST(Pareto, IndependentOfOrder) {
    std::vector<Cost> c = costs();
    std::vector<size_t> perm(c.size());
    for (size_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::reverse(perm.begin(), perm.end());
    std::rotate(perm.begin(), perm.begin() + 4, perm.end());
    std::vector<Cost> shuffled;
    for (size_t i : perm) shuffled.push_back(c[i]);
    std::vector<bool> front = pareto_front(shuffled);
    for (size_t k = 0; k < perm.size(); ++k) EXPECT_EQ(front[k], table[perm[k]].front) << "row " << perm[k];
}

TEST(Pareto, AllDuplicatesAreOnTheFront) {
    std::vector<bool> front = pareto_front({{3, 1}, {3, 1}, {3, 1}});
    EXPECT_EQ(front, (std::vector<bool>{true, true, true}));
    EXPECT_TRUE(pareto_front({}).empty());
    EXPECT_EQ(pareto_front({{1, 0}}), std::vector<bool>{true});
}

TEST(Pareto, FrontOrderIsByTimeThenIndex) {
    std::vector<Cost> c = costs();
    EXPECT_EQ(front_order(c, pareto_front(c)), (std::vector<size_t>{0, 1, 4, 5, 7}));
}

} // namespace
} // namespace lobe::tradeoff
