#include "NarrowGapGenerator.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace ompl_frtree
{
    namespace bench
    {
        namespace
        {
            void require(bool ok, const char *field, const char *message)
            {
                if (!ok)
                    throw std::invalid_argument(std::string("narrow_gap: ") + field + ": " + message);
            }

            void validate(const NarrowGapParams &p)
            {
                require(p.length > 4.0 && std::isfinite(p.length), "length", "must be finite and above 4 m");
                require(p.width > 3.0 && std::isfinite(p.width), "width", "must be finite and above 3 m");
                require(p.wallThickness > 0.0 && p.wallThickness < 1.0, "wall_thickness", "must be in (0, 1) m");
                require(p.passableMin > 0.0 && p.passableMin <= p.passableMax, "passable", "needs 0 < min <= max");
                require(p.blockedMin > 0.0 && p.blockedMin <= p.blockedMax, "blocked", "needs 0 < min <= max");
                require(p.blockedMax + p.passableMax + 2.0 < p.width, "width", "too narrow for both openings");
                require(p.trees >= 0 && p.trees <= 100, "trees", "must be in [0, 100]");
                require(2.0 * p.lateralMargin < p.width, "lateral_margin", "must be below half the width");
            }

            /** \brief Wall boxes along x = xw covering [0, width] except the openings [a0, a1] and [b0, b1]. */
            void addWall(World &world, double xw, double thickness, double width, double a0, double a1, double b0,
                         double b1)
            {
                if (a0 > b0)
                {
                    std::swap(a0, b0);
                    std::swap(a1, b1);
                }
                const double cuts[4][2] = {{0.0, a0}, {a1, b0}, {b1, width}, {0.0, 0.0}};
                for (int i = 0; i < 3; ++i)
                {
                    const double lo = cuts[i][0], hi = cuts[i][1];
                    if (hi - lo > 1e-6)
                        world.addObstacle(BoxObstacle{{xw, 0.5 * (lo + hi)}, {thickness, hi - lo}, 0.0});
                }
            }
        }  // namespace

        Scenario generateNarrowGap(const NarrowGapParams &p)
        {
            validate(p);
            std::mt19937_64 rng(p.seed);
            std::uniform_real_distribution<double> lateral(p.lateralMargin, p.width - p.lateralMargin);
            Scenario s;
            s.name = "narrow_gap_" + std::to_string(p.seed);
            s.world = World(Box2(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(p.length, p.width)));
            s.robot = p.robot;
            s.sensor = p.sensor;
            s.goalTolerance = p.goalTolerance;
            const Eigen::Vector2d start(p.endMargin, lateral(rng)), goal(p.length - p.endMargin, lateral(rng));
            s.start = Pose2(start, std::atan2(goal.y() - start.y(), goal.x() - start.x()));
            s.goal = goal;

            // The trap: centred where the straight line crosses the wall (kept off the sides).
            const double xw = 0.5 * p.length;
            const double blocked = std::uniform_real_distribution<double>(p.blockedMin, p.blockedMax)(rng);
            const double yLine = start.y() + (goal.y() - start.y()) * (xw - start.x()) / (goal.x() - start.x());
            const double a0 = std::clamp(yLine - 0.5 * blocked, 0.5, p.width - 0.5 - blocked);
            // The way: at least 0.5 m of wall from the trap and from the sides.
            const double passable = std::uniform_real_distribution<double>(p.passableMin, p.passableMax)(rng);
            std::uniform_real_distribution<double> where(0.5, p.width - 0.5 - passable);
            double b0 = where(rng);
            for (int attempts = 0; b0 < a0 + blocked + 0.5 && b0 + passable > a0 - 0.5; ++attempts, b0 = where(rng))
                require(attempts < 10000, "width", "leaves no room for the passable opening");
            addWall(s.world, xw, p.wallThickness, p.width, a0, a0 + blocked, b0, b0 + passable);

            // Trees away from the wall (0.8 m), the start and goal (1 m) and each other (0.6 m between centres).
            std::uniform_real_distribution<double> x(0.3, p.length - 0.3), y(0.3, p.width - 0.3), r(0.1, 0.2);
            std::vector<Eigen::Vector2d> placed;
            for (int attempts = 0; static_cast<int>(placed.size()) < p.trees && attempts < 10000; ++attempts)
            {
                const Eigen::Vector2d c(x(rng), y(rng));
                bool ok = std::abs(c.x() - xw) > 0.8 && (c - start).norm() > 1.0 && (c - goal).norm() > 1.0;
                for (const auto &q : placed)
                    ok = ok && (c - q).norm() > 0.6;
                if (!ok)
                    continue;
                placed.push_back(c);
                s.world.addObstacle(CircleObstacle{c, r(rng)});
            }
            return s;
        }
    }  // namespace bench
}  // namespace ompl_frtree
