#include "ompl_frtree/optimization/CorridorPathOptimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <ompl/base/spaces/SE2StateSpace.h>

#include "ompl_frtree/geometry/Segment.h"
#include "ompl_frtree/optimization/ObstacleSampling.h"
#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/GroundTruth.h"
#include "ompl_frtree/adapter/StatePose.h"

namespace ompl_frtree
{
    namespace
    {
        namespace ob = ompl::base;

        /** \brief Positions closer than this are one point (m). */
        constexpr double kSamePoint = 1e-9;

        /** \brief Douglas-Peucker: marks the points of [first, last] to keep. */
        void simplify(const std::vector<Eigen::Vector2d> &points, std::size_t first, std::size_t last, double tolerance,
                      std::vector<bool> &keep)
        {
            double worst = -1.0;
            std::size_t index = first;
            for (std::size_t i = first + 1; i < last; ++i)
            {
                const double d = pointSegmentDistance(points[i], points[first], points[last]);
                if (d > worst)
                {
                    worst = d;
                    index = i;
                }
            }
            if (worst <= tolerance)
                return;
            keep[index] = true;
            simplify(points, first, index, tolerance, keep);
            simplify(points, index, last, tolerance, keep);
        }

        /** \brief The path simplified (Douglas-Peucker on the positions) with no segment longer than
            \e maxLength (longer ones are split, interpolating the pose). */
        std::vector<Pose2> corridorPolyline(const std::vector<Pose2> &poses, double tolerance, double maxLength)
        {
            std::vector<Eigen::Vector2d> points;
            for (const Pose2 &pose : poses)
                points.push_back(pose.position());
            std::vector<bool> keep(points.size(), false);
            keep.front() = keep.back() = true;
            simplify(points, 0, points.size() - 1, tolerance, keep);
            std::vector<Pose2> polyline{poses.front()};
            for (std::size_t i = 1; i < poses.size(); ++i)
            {
                if (!keep[i])
                    continue;
                const Pose2 from = polyline.back();
                const int pieces =
                    std::max(1, static_cast<int>(std::ceil((points[i] - from.position()).norm() / maxLength)));
                for (int k = 1; k <= pieces; ++k)
                    polyline.push_back(from.interpolate(poses[i], static_cast<double>(k) / pieces));
            }
            return polyline;
        }

        /** \brief A convex region around a free convex \e seed inside \e bounds that keeps every obstacle point at
            least \e margin outside: nearest point first, the half-plane through it (pulled in by margin) normal to
            the direction from the seed, which keeps the seed inside; points beyond it are then excluded and
            dropped. Empty if some point is closer than margin to the seed. The decomposition's step 4 with the
            seed polygon in place of the ellipse, for the path's end states, whose footprint a region around a
            segment need not contain. */
        ConvexPolygon growRegion(const ConvexPolygon &seed, std::vector<Eigen::Vector2d> points, const Box2 &bounds,
                                 double margin)
        {
            std::vector<HalfPlane> planes;
            while (!points.empty())
            {
                auto distance = [&](const Eigen::Vector2d &p) { return (p - seed.nearestPoint(p)).norm(); };
                const auto nearest =
                    std::min_element(points.begin(), points.end(),
                                     [&](const auto &a, const auto &b) { return distance(a) < distance(b); });
                const Eigen::Vector2d o = *nearest, q = seed.nearestPoint(o);
                if ((o - q).norm() < margin)
                    return ConvexPolygon();
                const Eigen::Vector2d normal = (o - q).normalized();
                planes.push_back(HalfPlane{normal, normal.dot(o) - margin});
                points.erase(std::remove_if(points.begin(), points.end(),
                                            [&](const Eigen::Vector2d &p) { return normal.dot(p) >= normal.dot(o); }),
                             points.end());
            }
            return ConvexPolygon::fromHalfPlanes(planes, bounds);
        }

        /** \brief Points every \e resolution of arc length along the positions of \e poses (both ends included). */
        std::vector<Eigen::Vector2d> resample(const std::vector<Pose2> &poses, double resolution)
        {
            std::vector<Eigen::Vector2d> out{poses.front().position()};
            double carried = 0.0;  // arc length since the last emitted point
            for (std::size_t i = 1; i < poses.size(); ++i)
            {
                const Eigen::Vector2d a = poses[i - 1].position(), b = poses[i].position();
                const double length = (b - a).norm();
                double at = resolution - carried;
                for (; at <= length; at += resolution)
                    out.push_back(a + (at / length) * (b - a));
                carried = length - (at - resolution);
            }
            if ((out.back() - poses.back().position()).norm() > kSamePoint)
                out.push_back(poses.back().position());
            return out;
        }
    }  // namespace

    PathQuality PathQuality::measure(const std::vector<Pose2> &poses, double resolution)
    {
        if (!(resolution > 0.0))
            throw std::invalid_argument("PathQuality::measure: resolution must be positive");
        PathQuality quality;
        if (poses.empty())
            return quality;
        for (std::size_t i = 1; i < poses.size(); ++i)
        {
            quality.length += (poses[i].position() - poses[i - 1].position()).norm();
            quality.rotation += std::abs(angleDifference(poses[i].yaw, poses[i - 1].yaw));
        }
        const std::vector<Eigen::Vector2d> points = resample(poses, resolution);
        for (std::size_t i = 1; i + 1 < points.size(); ++i)
        {
            const Eigen::Vector2d in = points[i] - points[i - 1], out = points[i + 1] - points[i];
            if (in.norm() <= kSamePoint || out.norm() <= kSamePoint)
                continue;
            const double turning = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
            quality.bendingEnergy += turning * turning / resolution;
        }
        return quality;
    }

    struct CorridorPathOptimizer::Impl
    {
        ob::SpaceInformationPtr si;
        Footprint footprint;
        PathOptimizerParams params;
        CorridorOptimizer optimizer;
        LineSegmentDecomposition decomposition;
        std::shared_ptr<const World> world;
        std::unique_ptr<CollisionChecker> checker;
        std::vector<Eigen::Vector2d> obstaclePoints;
        PathOptimizationStats stats;

        Impl(ob::SpaceInformationPtr s, const Footprint &f, RobotModel model, double maxSpeed, double maxYawRate,
             const PathOptimizerParams &p)
            : si(std::move(s)),
              footprint(f),
              params(p),
              optimizer(f, model, maxSpeed, maxYawRate, p.optimizer),
              decomposition(p.decomposition)
        {
        }

        bool fail(const std::string &why)
        {
            stats.message = why;
            return false;
        }

        /** \brief Runs one optimize() call: fresh stats, and its wall time. */
        template <typename Work>
        bool timed(Work &&work)
        {
            stats = PathOptimizationStats();
            const auto begin = std::chrono::steady_clock::now();
            const bool accepted = work();
            stats.timeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
            return accepted;
        }

        PathQuality measure(const ompl::geometric::PathGeometric &path) const
        {
            PathQuality quality = PathQuality::measure(pathPoses(path), params.qualityResolution);
            quality.omplSmoothness = path.smoothness();
            return quality;
        }

        /** \brief The free region for the path segment \e a -> \e b: the line-segment decomposition's, unless it
            cuts the robot at either end; then one grown around the robot at both ends (their convex hull), so that
            consecutive regions always share the robot's pose at their common end and the hand-over there is
            feasible. The decomposition's region is kept when the hull is not free. */
        ConvexPolygon segmentRegion(const Pose2 &a, const Pose2 &b) const
        {
            const double halfWidth = params.decomposition.halfWidth;
            const ConvexPolygon region = (b.position() - a.position()).norm() > kSamePoint
                                             ? decomposition.decompose(a.position(), b.position(), obstaclePoints)
                                             : decomposition.seed(a.position(), obstaclePoints, halfWidth);
            const double needed = params.optimizer.margin;
            if (region.footprintSlack(footprint, a) >= needed && region.footprintSlack(footprint, b) >= needed)
                return region;
            std::vector<Eigen::Vector2d> ends = footprint.verticesAt(a);
            const std::vector<Eigen::Vector2d> atB = footprint.verticesAt(b);
            ends.insert(ends.end(), atB.begin(), atB.end());
            const ConvexPolygon seed = ConvexPolygon::fromPoints(ends);
            const Box2 box = seed.boundingBox();
            const Eigen::Vector2d reach = Eigen::Vector2d::Constant(halfWidth);
            const Box2 bounds(box.min() - reach, box.max() + reach);
            // The smallest margin that keeps a region off the obstacle boundaries between their samples.
            const double growthMargin = 0.5 * params.obstacleSpacing;
            const Box2 nearby(bounds.min() - Eigen::Vector2d::Constant(growthMargin),
                              bounds.max() + Eigen::Vector2d::Constant(growthMargin));
            std::vector<Eigen::Vector2d> points;
            for (const Eigen::Vector2d &o : obstaclePoints)
                if (nearby.contains(o))
                    points.push_back(o);
            const ConvexPolygon grown = growRegion(seed, std::move(points), bounds, growthMargin);
            return grown.isEmpty() ? region : grown;
        }

        /** \brief Regions around the segments of the simplified path (region i around its segment i), and the
            poses between consecutive segments, where consecutive regions hand over. */
        std::vector<ConvexPolygon> corridorFor(const std::vector<Pose2> &poses, std::vector<Pose2> &handOvers) const
        {
            const std::vector<Pose2> polyline =
                corridorPolyline(poses, params.simplifyTolerance, params.maxSegmentLength);
            std::vector<ConvexPolygon> corridor;
            for (std::size_t i = 0; i + 1 < polyline.size() || (i == 0 && polyline.size() == 1); ++i)
                corridor.push_back(segmentRegion(polyline[i], polyline[std::min(i + 1, polyline.size() - 1)]));
            handOvers.assign(polyline.begin() + 1, polyline.end() - 1);
            return corridor;
        }

        std::optional<std::vector<Pose2>> optimizeWindows(const std::vector<Pose2> &poses,
                                                          const std::vector<ConvexPolygon> &corridor,
                                                          const std::vector<Pose2> &handOvers,
                                                          const ob::PlannerTerminationCondition &ptc);
        std::string verify(const std::vector<Pose2> &dense) const;
        bool run(ompl::geometric::PathGeometric &path, const std::vector<ConvexPolygon> &corridor,
                 const std::vector<Pose2> &handOvers, const ob::PlannerTerminationCondition &ptc);
    };

    std::optional<std::vector<Pose2>> CorridorPathOptimizer::Impl::optimizeWindows(
        const std::vector<Pose2> &poses, const std::vector<ConvexPolygon> &corridor,
        const std::vector<Pose2> &handOvers, const ob::PlannerTerminationCondition &ptc)
    {
        const int regionCount = static_cast<int>(corridor.size());
        std::vector<Pose2> dense;
        CorridorProblem problem;
        problem.start = poses.front();
        Trajectory previous;
        for (int first = 0;;)
        {
            if (ptc)
            {
                fail("terminated before the end of the path");
                return std::nullopt;
            }
            const int end = std::min(first + params.regionsPerWindow, regionCount);
            const bool last = end == regionCount;
            problem.corridor.assign(corridor.begin() + first, corridor.begin() + end);
            if (!handOvers.empty())
                problem.handOverPoses.assign(handOvers.begin() + first, handOvers.begin() + end - 1);
            problem.target = last ? poses.back().position() : corridor[end - 1].intersection(corridor[end]).centroid();
            if (last)
                problem.goal = poses.back();
            const OptimizationResult result = optimizer.solve(problem, previous.empty() ? nullptr : &previous);
            ++stats.windows;
            stats.iterations += result.iterations;
            if (!result.success)
            {
                fail("regions " + std::to_string(first) + " to " + std::to_string(end - 1) + ": " + result.message);
                return std::nullopt;
            }
            // Keep the trajectory up to the hand-over knot into local region `commit` (or all of it at the end).
            const Trajectory &trajectory = result.trajectory;
            const int commit = std::min(params.commitRegions, end - first - 1);
            std::size_t stop = trajectory.knots.size() - 1;
            for (std::size_t k = 0; !last && k < trajectory.regions.size(); ++k)
                if (trajectory.regions[k].last == commit && trajectory.regions[k].isHandOver())
                {
                    stop = k;
                    break;
                }
            Trajectory kept;
            kept.knots.assign(trajectory.knots.begin(), trajectory.knots.begin() + stop + 1);
            const std::vector<Pose2> part = kept.densify(params.optimizer.denseStep, params.optimizer.denseYawStep);
            dense.insert(dense.end(), part.begin() + (dense.empty() ? 0 : 1), part.end());
            if (last)
                return dense;
            problem.start = trajectory.knots[stop];
            problem.startVelocity = trajectory.controls[stop];
            previous = trajectory;
            first += commit;
        }
    }

    std::string CorridorPathOptimizer::Impl::verify(const std::vector<Pose2> &dense) const
    {
        ob::State *state = si->allocState();
        std::string problem;
        for (std::size_t i = 0; i < dense.size() && problem.empty(); ++i)
        {
            poseToState(dense[i], state);
            if (!si->isValid(state))
                problem = "state " + std::to_string(i) + " of the optimized path is invalid";
        }
        si->freeState(state);
        if (problem.empty() && checker)
        {
            const PathCheck check = checkPath(*checker, dense, params.collisionResolution);
            if (!check.collisionFree)
                problem = "the optimized path collides with the world at state " + std::to_string(check.firstCollision);
        }
        return problem;
    }

    bool CorridorPathOptimizer::Impl::run(ompl::geometric::PathGeometric &path,
                                          const std::vector<ConvexPolygon> &corridor,
                                          const std::vector<Pose2> &handOvers,
                                          const ob::PlannerTerminationCondition &ptc)
    {
        const std::vector<Pose2> poses = pathPoses(path);
        if (poses.size() < 2)
            return fail("the path has fewer than two states");
        stats.before = measure(path);
        stats.regions = static_cast<int>(corridor.size());
        if (corridor.empty())
            return fail("corridor is empty");
        const std::optional<std::vector<Pose2>> dense = optimizeWindows(poses, corridor, handOvers, ptc);
        if (!dense)
            return false;
        const std::string problem = verify(*dense);
        if (!problem.empty())
            return fail(problem);
        // The input's own end states, the optimized poses between them.
        ompl::geometric::PathGeometric result(si, path.getState(0));
        appendPoses(std::vector<Pose2>(dense->begin() + 1, dense->end() - 1), result);
        result.append(path.getState(path.getStateCount() - 1));
        stats.after = measure(result);
        if (params.requireNoLonger && stats.after.length > stats.before.length)
            return fail("the optimized path is longer than the input");
        path = result;
        stats.accepted = true;
        stats.message = "optimized";
        return true;
    }

    CorridorPathOptimizer::CorridorPathOptimizer(ob::SpaceInformationPtr si, const Footprint &footprint,
                                                 RobotModel model, double maxSpeed, double maxYawRate,
                                                 const PathOptimizerParams &params)
        : impl_(std::make_unique<Impl>(std::move(si), footprint, model, maxSpeed, maxYawRate, params))
    {
        auto require = [](bool ok, const char *what)
        {
            if (!ok)
                throw std::invalid_argument(std::string("CorridorPathOptimizer: ") + what);
        };
        const ob::SpaceInformationPtr &s = impl_->si;
        require(s && dynamic_cast<const ob::SE2StateSpace *>(s->getStateSpace().get()) != nullptr,
                "the state space must be an ompl::base::SE2StateSpace");
        require(params.obstacleSpacing > 0.0, "PathOptimizerParams::obstacleSpacing must be positive");
        require(params.simplifyTolerance >= 0.0, "PathOptimizerParams::simplifyTolerance must be non-negative");
        require(params.maxSegmentLength > 0.0, "PathOptimizerParams::maxSegmentLength must be positive");
        require(params.regionsPerWindow >= 2, "PathOptimizerParams::regionsPerWindow must be at least 2");
        require(params.commitRegions >= 1 && params.commitRegions < params.regionsPerWindow,
                "PathOptimizerParams::commitRegions must be in [1, regionsPerWindow)");
        require(params.collisionResolution > 0.0, "PathOptimizerParams::collisionResolution must be positive");
        require(params.qualityResolution > 0.0, "PathOptimizerParams::qualityResolution must be positive");
    }

    CorridorPathOptimizer::~CorridorPathOptimizer() = default;

    void CorridorPathOptimizer::setWorld(std::shared_ptr<const World> world)
    {
        if (!world)
            throw std::invalid_argument("CorridorPathOptimizer::setWorld: world is null");
        world->validate();
        impl_->checker = std::make_unique<CollisionChecker>(*world, impl_->footprint);
        impl_->obstaclePoints = sampleObstacleBoundaries(*world, impl_->params.obstacleSpacing);
        impl_->world = std::move(world);
    }

    std::vector<ConvexPolygon> CorridorPathOptimizer::buildCorridor(const std::vector<Pose2> &poses) const
    {
        std::vector<Pose2> handOvers;
        return impl_->world && !poses.empty() ? impl_->corridorFor(poses, handOvers) : std::vector<ConvexPolygon>();
    }

    bool CorridorPathOptimizer::optimize(ompl::geometric::PathGeometric &path,
                                         const ob::PlannerTerminationCondition &ptc)
    {
        return impl_->timed(
            [&]
            {
                if (!impl_->world)
                    return impl_->fail("no world is set (setWorld) to build the corridor from");
                const std::vector<Pose2> poses = pathPoses(path);
                std::vector<Pose2> handOvers;
                const std::vector<ConvexPolygon> corridor =
                    poses.empty() ? std::vector<ConvexPolygon>() : impl_->corridorFor(poses, handOvers);
                return impl_->run(path, corridor, handOvers, ptc);
            });
    }

    bool CorridorPathOptimizer::optimize(ompl::geometric::PathGeometric &path,
                                         const std::vector<ConvexPolygon> &corridor,
                                         const ob::PlannerTerminationCondition &ptc)
    {
        return impl_->timed([&] { return impl_->run(path, corridor, {}, ptc); });
    }

    const PathOptimizationStats &CorridorPathOptimizer::lastStats() const
    {
        return impl_->stats;
    }

    const PathOptimizerParams &CorridorPathOptimizer::params() const
    {
        return impl_->params;
    }
}  // namespace ompl_frtree
