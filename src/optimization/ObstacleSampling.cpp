#include "ompl_frtree/optimization/ObstacleSampling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

namespace ompl_frtree
{
    namespace
    {
        /** \brief Collects boundary points inside the region of interest, refusing to grow without bound. */
        class BoundarySampler
        {
        public:
            BoundarySampler(double spacing, const Box2 &roi, std::size_t maxPoints)
                : spacing_(spacing), roi_(roi), maxPoints_(maxPoints)
            {
            }

            /** \brief Both end points and points between them no more than spacing apart. */
            void segment(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
            {
                if (!roi_.isEmpty() && !touchesRoi(Box2(a.cwiseMin(b), a.cwiseMax(b))))
                    return;
                const int n = intervals((b - a).norm());
                for (int i = 0; i <= n; ++i)
                    add(a + (static_cast<double>(i) / n) * (b - a));
            }

            void circle(const Eigen::Vector2d &center, double radius)
            {
                const Eigen::Vector2d r(radius, radius);
                if (!roi_.isEmpty() && !touchesRoi(Box2(center - r, center + r)))
                    return;
                const int n = std::max(3, intervals(2.0 * M_PI * radius));
                for (int i = 0; i < n; ++i)
                    add(center + radius * unitVector(2.0 * M_PI * i / n));
            }

            void polygon(const ConvexPolygon &polygon)
            {
                const std::vector<Eigen::Vector2d> &v = polygon.vertices();
                for (std::size_t i = 0; i < v.size(); ++i)
                    segment(v[i], v[(i + 1) % v.size()]);
            }

            std::vector<Eigen::Vector2d> take() { return std::move(points_); }

        private:
            bool touchesRoi(const Box2 &box) const { return roi_.intersects(box); }

            int intervals(double length)
            {
                const double n = std::ceil(length / spacing_);
                if (n > static_cast<double>(maxPoints_))
                    throw std::invalid_argument("sampleObstacleBoundaries: spacing too small for the world");
                return std::max(1, static_cast<int>(n));
            }

            void add(const Eigen::Vector2d &p)
            {
                if (!roi_.isEmpty() && !roi_.contains(p))
                    return;
                if (points_.size() >= maxPoints_)
                    throw std::invalid_argument("sampleObstacleBoundaries: more than maxPoints points");
                points_.push_back(p);
            }

            double spacing_;
            Box2 roi_;
            std::size_t maxPoints_;
            std::vector<Eigen::Vector2d> points_;
        };

        /** \brief The cell edges between occupied cells and free cells (or the grid's outside). */
        void sampleGrid(const OccupancyGrid &grid, BoundarySampler &sampler)
        {
            auto occupied = [&](int row, int col)
            { return row >= 0 && col >= 0 && row < grid.height && col < grid.width && grid.isOccupied(row, col); };
            const double r = grid.resolution;
            for (int row = 0; row < grid.height; ++row)
                for (int col = 0; col < grid.width; ++col)
                {
                    if (!grid.isOccupied(row, col))
                        continue;
                    const Eigen::Vector2d lo = grid.origin + Eigen::Vector2d(col * r, row * r);
                    const Eigen::Vector2d dx(r, 0.0), dy(0.0, r);
                    if (!occupied(row - 1, col))
                        sampler.segment(lo, lo + dx);
                    if (!occupied(row + 1, col))
                        sampler.segment(lo + dy, lo + dx + dy);
                    if (!occupied(row, col - 1))
                        sampler.segment(lo, lo + dy);
                    if (!occupied(row, col + 1))
                        sampler.segment(lo + dx, lo + dx + dy);
                }
        }
    }  // namespace

    std::vector<Eigen::Vector2d> sampleObstacleBoundaries(const World &world, double spacing, const Box2 &roi,
                                                          std::size_t maxPoints)
    {
        if (!(spacing > 0.0) || !std::isfinite(spacing))
            throw std::invalid_argument("sampleObstacleBoundaries: spacing must be positive and finite");
        BoundarySampler sampler(spacing, roi, maxPoints);
        const Box2 &b = world.bounds();
        const Eigen::Vector2d corners[4] = {b.corner(Box2::BottomLeft), b.corner(Box2::BottomRight),
                                            b.corner(Box2::TopRight), b.corner(Box2::TopLeft)};
        for (int i = 0; i < 4; ++i)
            sampler.segment(corners[i], corners[(i + 1) % 4]);
        for (const Obstacle &obstacle : world.obstacles())
        {
            if (const auto *c = std::get_if<CircleObstacle>(&obstacle))
                sampler.circle(c->center, c->radius);
            else
                sampler.polygon(obstaclePolygon(obstacle));
        }
        if (world.grid())
            sampleGrid(*world.grid(), sampler);
        return sampler.take();
    }
}  // namespace ompl_frtree
