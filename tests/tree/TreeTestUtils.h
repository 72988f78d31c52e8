#ifndef OMPL_FRTREE_TESTS_TREE_TREE_TEST_UTILS_
#define OMPL_FRTREE_TESTS_TREE_TREE_TEST_UTILS_

// Hand-built material for the tree tests: region sequences made of rectangles, so every centre is known
// exactly and the tests do not depend on perception or decomposition.

#include <algorithm>
#include <cmath>
#include <vector>

#include "ompl_frtree/tree/DynamicTreeUpdate.h"

namespace ompl_frtree
{
    namespace test
    {
        // Sub-segments of the ray, as fractions of its length L: Q_A = [0, 0.6], Q_B = [0.3, 0.8],
        // Q_C = [0.5, 1]. The centres of Q_A, Q_A ∩ Q_B and Q_B lie on the ray at 0.3 L, 0.45 L and 0.55 L,
        // so the edge from the ray's origin is straight and has length 0.55 L, and C(Q_C) is at 0.75 L. The
        // intersections are 0.3 L long: wide and large enough for the paper's box robot once L >= 1.4 m.
        constexpr double kEdgeFraction = 0.55;
        constexpr double kFurthestFraction = 0.75;

        inline ConvexPolygon rectangleAlong(const Eigen::Vector2d &origin, double angle, double from, double to,
                                            double width)
        {
            return ConvexPolygon::fromOrientedBox(origin + 0.5 * (from + to) * unitVector(angle),
                                                  Eigen::Vector2d(to - from, width), angle);
        }

        // Three rectangles of the given width along the ray from origin at angle, of length L.
        inline RegionSequence rayRectangles(const Eigen::Vector2d &origin, double angle, double length,
                                            double width = 1.0)
        {
            RegionSequence s;
            s.regions[0] = rectangleAlong(origin, angle, 0.0, 0.6 * length, width);
            s.regions[1] = rectangleAlong(origin, angle, 0.3 * length, 0.8 * length, width);
            s.regions[2] = rectangleAlong(origin, angle, 0.5 * length, length, width);
            s.replanPoint = s.regions[1].centroid();
            return s;
        }

        inline InterestingDirection direction(double angle, double freeLength,
                                              DirectionRule rule = DirectionRule::FreeGapMiddle)
        {
            InterestingDirection d;
            d.angle = angle;
            d.freeLength = freeLength;
            d.rule = rule;
            return d;
        }

        // A child along the ray from origin: its direction and its rectangles.
        inline DirectedSequence along(const Eigen::Vector2d &origin, double angle, double length, double width = 1.0)
        {
            return {direction(angle, length), rayRectangles(origin, angle, length, width)};
        }

        // The replan point and C(Q_C) of a child made by along().
        inline Eigen::Vector2d replanAlong(const Eigen::Vector2d &origin, double angle, double length)
        {
            return origin + kEdgeFraction * length * unitVector(angle);
        }

        inline Eigen::Vector2d furthestAlong(const Eigen::Vector2d &origin, double angle, double length)
        {
            return origin + kFurthestFraction * length * unitVector(angle);
        }

        // The 0.6 x 0.4 m box robot of the paper's maze experiment (area 0.24, minimum width 0.4).
        inline Footprint paperBox()
        {
            return Footprint::box(0.6, 0.4);
        }

        // Points along the segment a -> b, at most spacing apart (obstacles for seed regions).
        inline std::vector<Eigen::Vector2d> wallPoints(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                                                       double spacing = 0.05)
        {
            const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
            std::vector<Eigen::Vector2d> points;
            for (int i = 0; i <= n; ++i)
                points.push_back(a + (b - a) * (static_cast<double>(i) / n));
            return points;
        }
    }  // namespace test
}  // namespace ompl_frtree

#endif
