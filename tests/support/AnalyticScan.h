// Hand-made scans for the perception and decomposition tests and benchmarks: exact ray casts against line
// segments and circles, independent of the world layer.
#ifndef OMPL_FRTREE_TESTS_SUPPORT_ANALYTIC_SCAN_
#define OMPL_FRTREE_TESTS_SUPPORT_ANALYTIC_SCAN_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    namespace testing
    {
        /** \brief A wall: the segment from a to b. */
        struct Wall
        {
            Eigen::Vector2d a, b;
        };

        /** \brief A round obstacle. */
        struct Circle
        {
            Eigen::Vector2d center;
            double radius;
        };

        /** \brief Obstacles for ray casting. */
        struct Scene
        {
            std::vector<Wall> walls;
            std::vector<Circle> circles;

            /** \brief Distance along the ray o + t u (unit u) to the first obstacle, or +infinity. */
            double cast(const Eigen::Vector2d &o, const Eigen::Vector2d &u) const
            {
                double best = std::numeric_limits<double>::infinity();
                for (const auto &w : walls)
                {
                    const Eigen::Vector2d e = w.b - w.a, d = w.a - o;
                    const double den = u.x() * e.y() - u.y() * e.x();
                    if (std::abs(den) < 1e-15)
                        continue;
                    const double t = (d.x() * e.y() - d.y() * e.x()) / den;
                    const double s = (d.x() * u.y() - d.y() * u.x()) / den;
                    if (t > 0.0 && s >= 0.0 && s <= 1.0)
                        best = std::min(best, t);
                }
                for (const auto &c : circles)
                {
                    const Eigen::Vector2d d = o - c.center;
                    const double bq = d.dot(u), cq = d.squaredNorm() - c.radius * c.radius;
                    const double disc = bq * bq - cq;
                    if (disc < 0.0)
                        continue;
                    const double t = -bq - std::sqrt(disc);
                    if (t > 0.0)
                        best = std::min(best, t);
                }
                return best;
            }

            /** \brief True iff \e p lies inside (or on) a circle, or within \e tolerance of a wall. */
            bool occupied(const Eigen::Vector2d &p, double tolerance = 0.0) const
            {
                for (const auto &c : circles)
                    if ((p - c.center).norm() <= c.radius + tolerance)
                        return true;
                for (const auto &w : walls)
                {
                    const Eigen::Vector2d e = w.b - w.a;
                    const double t = std::clamp((p - w.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
                    if ((w.a + t * e - p).norm() <= tolerance)
                        return true;
                }
                return false;
            }
        };

        /** \brief A scan of \e scene from \e pose: \e beams beams over \e fov (rad) like the world's lidar (full
            circle: -pi + k 2pi/N; otherwise -fov/2 .. fov/2 inclusive); no return beyond \e maxRange; optional
            Gaussian range noise. */
        inline Scan castScan(const Scene &scene, const Pose2 &pose, double maxRange, int beams = 720,
                             double fov = 2.0 * M_PI, double noise = 0.0, std::mt19937_64 *rng = nullptr)
        {
            Scan scan;
            scan.pose = pose;
            scan.maxRange = maxRange;
            const bool full = fov >= 2.0 * M_PI - 1e-12;
            std::normal_distribution<double> gauss(0.0, noise);
            for (int k = 0; k < beams; ++k)
            {
                const double a =
                    full ? -M_PI + k * 2.0 * M_PI / beams : (beams == 1 ? 0.0 : -0.5 * fov + k * fov / (beams - 1));
                double r = scene.cast(pose.position(), unitVector(pose.yaw + a));
                if (r > maxRange)
                    r = std::numeric_limits<double>::infinity();
                else if (noise > 0.0 && rng)
                    r = std::clamp(r + gauss(*rng), 0.0, maxRange);
                scan.angles.push_back(a);
                scan.ranges.push_back(r);
            }
            return scan;
        }

        /** \brief \e count random circles in the box [lo, hi], radii in [rMin, rMax], none within \e clearance of
            \e keepFree (the sensor). */
        inline std::vector<Circle> randomForest(std::mt19937_64 &rng, int count, const Eigen::Vector2d &lo,
                                                const Eigen::Vector2d &hi, double rMin, double rMax,
                                                const Eigen::Vector2d &keepFree, double clearance)
        {
            std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), ur(rMin, rMax);
            std::vector<Circle> circles;
            while (static_cast<int>(circles.size()) < count)
            {
                const Circle c{{ux(rng), uy(rng)}, ur(rng)};
                if ((c.center - keepFree).norm() > c.radius + clearance)
                    circles.push_back(c);
            }
            return circles;
        }

        /** \brief The four walls of the box [lo, hi]. */
        inline std::vector<Wall> boxWalls(const Eigen::Vector2d &lo, const Eigen::Vector2d &hi)
        {
            const Eigen::Vector2d a = lo, b(hi.x(), lo.y()), c = hi, d(lo.x(), hi.y());
            return {{a, b}, {b, c}, {c, d}, {d, a}};
        }

        /** \brief The paper's dense forest: \e count circles (radius 0.1 .. 0.25 m) at a fixed seed in the walled
            15 x 5 m area (1 obstacle per m^2 for 75), none within 0.4 m of the sensor at the centre. */
        inline Scene denseForest(std::uint64_t seed = 42, int count = 75)
        {
            std::mt19937_64 rng(seed);
            const Eigen::Vector2d lo(0.0, 0.0), hi(15.0, 5.0), sensor(7.5, 2.5);
            Scene s;
            s.circles = randomForest(rng, count, lo, hi, 0.1, 0.25, sensor, 0.4);
            s.walls = boxWalls(lo, hi);
            return s;
        }

        /** \brief A 720-beam, 5 m scan of denseForest() from its centre. */
        inline Scan denseForestScan(std::uint64_t seed = 42)
        {
            return castScan(denseForest(seed), Pose2(7.5, 2.5, 0.0), 5.0);
        }
    }  // namespace testing
}  // namespace ompl_frtree

#endif
