#include "ompl_frtree/world/Lidar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_frtree
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        // Directions with a component smaller than this are treated as parallel to the axis or edge.
        constexpr double kParallel = 1e-15;
        // A field of view within this many degrees of 360 is a full circle.
        constexpr double kFullCircleDeg = 1e-9;

        bool fullCircle(const LidarParams &p)
        {
            return p.fovDeg >= 360.0 - kFullCircleDeg;
        }

        void validate(const LidarParams &p)
        {
            if (!(p.range > 0.0) || !std::isfinite(p.range))
                throw std::invalid_argument("LidarParams::range must be positive and finite");
            if (!(p.fovDeg > 0.0) || !(p.fovDeg <= 360.0))
                throw std::invalid_argument("LidarParams::fovDeg must be in (0, 360]");
            if (p.beams < 1)
                throw std::invalid_argument("LidarParams::beams must be >= 1");
            if (!(p.noiseStddev >= 0.0) || !std::isfinite(p.noiseStddev))
                throw std::invalid_argument("LidarParams::noiseStddev must be finite and >= 0");
            if (!p.offset.isFinite())
                throw std::invalid_argument("LidarParams::offset must be finite");
            if (!(p.dropoutProbability >= 0.0) || !(p.dropoutProbability < 1.0))
                throw std::invalid_argument("LidarParams::dropoutProbability must be in [0, 1)");
        }

        // Ray parameter of the exit from the closed box around o (o inside), 0 if o is outside.
        double exitBox(const Box2 &box, const Eigen::Vector2d &o, const Eigen::Vector2d &d)
        {
            if (!box.contains(o))
                return 0.0;
            double t = kInf;
            for (int i = 0; i < 2; ++i)
            {
                if (d[i] > kParallel)
                    t = std::min(t, (box.max()[i] - o[i]) / d[i]);
                else if (d[i] < -kParallel)
                    t = std::min(t, (box.min()[i] - o[i]) / d[i]);
            }
            return t;
        }

        // Slab clipping of the ray against a box: the parameter interval [t0, t1] inside it, empty if t0 > t1.
        std::pair<double, double> clipToBox(const Box2 &box, const Eigen::Vector2d &o, const Eigen::Vector2d &d)
        {
            double t0 = -kInf, t1 = kInf;
            for (int i = 0; i < 2; ++i)
            {
                if (std::abs(d[i]) <= kParallel)
                {
                    if (o[i] < box.min()[i] || o[i] > box.max()[i])
                        return {kInf, -kInf};
                    continue;
                }
                double a = (box.min()[i] - o[i]) / d[i], b = (box.max()[i] - o[i]) / d[i];
                if (a > b)
                    std::swap(a, b);
                t0 = std::max(t0, a);
                t1 = std::min(t1, b);
            }
            return {t0, t1};
        }
    }  // namespace

    Lidar::Lidar(const World &world, const LidarParams &params) : world_(world), params_(params)
    {
        validate(params_);
        world_.validate();
        shapes_.reserve(world_.obstacles().size());
        for (const auto &o : world_.obstacles())
        {
            Shape shape;
            shape.bound = boundingCircle(o);
            shape.isCircle = std::holds_alternative<CircleObstacle>(o);
            if (!shape.isCircle)
                shape.polygon = obstaclePolygon(o);
            shapes_.push_back(std::move(shape));
        }
    }

    double Lidar::castShape(const Shape &shape, const Eigen::Vector2d &o, const Eigen::Vector2d &d)
    {
        if (shape.isCircle)
        {
            const Eigen::Vector2d m = o - shape.bound.center;
            const double b = m.dot(d), c = m.squaredNorm() - shape.bound.radius * shape.bound.radius;
            if (c <= 0.0)
                return 0.0;  // origin inside
            const double disc = b * b - c;
            if (disc < 0.0 || b > 0.0)
                return kInf;  // missed, or the circle lies behind
            return -b - std::sqrt(disc);
        }
        // Cyrus-Beck: clip the ray against each edge's half-plane n . x <= offset.
        double tEnter = -kInf, tExit = kInf;
        for (const auto &h : shape.polygon.halfPlanes())
        {
            const double denom = h.normal.dot(d), slack = h.slack(o);
            if (std::abs(denom) <= kParallel)
            {
                if (slack < 0.0)
                    return kInf;
                continue;
            }
            const double t = slack / denom;
            if (denom > 0.0)
                tExit = std::min(tExit, t);
            else
                tEnter = std::max(tEnter, t);
            if (tEnter > tExit)
                return kInf;
        }
        return tExit < 0.0 ? kInf : std::max(tEnter, 0.0);
    }

    double Lidar::castGrid(const Eigen::Vector2d &o, const Eigen::Vector2d &d, double maxRange) const
    {
        if (!world_.grid() || world_.grid()->width == 0 || world_.grid()->height == 0)
            return kInf;
        const OccupancyGrid &g = *world_.grid();
        const Box2 extent(g.origin, g.origin + g.resolution * Eigen::Vector2d(g.width, g.height));
        auto [t, tEnd] = clipToBox(extent, o, d);
        t = std::max(t, 0.0);
        tEnd = std::min(tEnd, maxRange);
        if (t > tEnd)
            return kInf;
        // Amanatides-Woo: step cell by cell, always across the nearer of the next x and y cell boundaries.
        const Eigen::Vector2d start = (o + t * d - g.origin) / g.resolution;
        const int limits[2] = {g.width, g.height};
        int cell[2], step[2];
        double tNext[2], tDelta[2];
        for (int i = 0; i < 2; ++i)
        {
            cell[i] = std::clamp(static_cast<int>(std::floor(start[i])), 0, limits[i] - 1);
            step[i] = d[i] > 0.0 ? 1 : -1;
            if (std::abs(d[i]) <= kParallel)
            {
                tNext[i] = tDelta[i] = kInf;
                continue;
            }
            const double boundary = g.origin[i] + g.resolution * (cell[i] + (d[i] > 0.0 ? 1 : 0));
            tNext[i] = (boundary - o[i]) / d[i];
            tDelta[i] = g.resolution / std::abs(d[i]);
        }
        while (t <= tEnd)
        {
            if (g.isOccupied(cell[1], cell[0]))
                return t;
            const int axis = tNext[0] < tNext[1] ? 0 : 1;
            t = tNext[axis];
            cell[axis] += step[axis];
            tNext[axis] += tDelta[axis];
            if (cell[axis] < 0 || cell[axis] >= limits[axis])
                break;
        }
        return kInf;
    }

    double Lidar::castStatic(const Eigen::Vector2d &o, const Eigen::Vector2d &d, double maxRange) const
    {
        return std::min(exitBox(world_.bounds(), o, d), castGrid(o, d, maxRange));
    }

    double Lidar::castRay(const Eigen::Vector2d &origin, double angle, double maxRange) const
    {
        const Eigen::Vector2d d = unitVector(angle);
        double t = castStatic(origin, d, maxRange);
        for (const auto &shape : shapes_)
            if ((shape.bound.center - origin).norm() - shape.bound.radius <= std::min(t, maxRange))
                t = std::min(t, castShape(shape, origin, d));
        return t <= maxRange ? t : kInf;
    }

    std::vector<double> Lidar::beamAngles() const
    {
        const int n = params_.beams;
        std::vector<double> angles(static_cast<std::size_t>(n), 0.0);
        const double fov = params_.fovDeg * M_PI / 180.0;
        const bool full = fullCircle(params_);
        const double first = full ? -M_PI : -0.5 * fov;
        const double step = full ? 2.0 * M_PI / n : (n > 1 ? fov / (n - 1) : 0.0);
        for (int k = 0; k < n; ++k)
            angles[static_cast<std::size_t>(k)] = n == 1 && !full ? 0.0 : first + k * step;
        return angles;
    }

    Scan Lidar::scan(const Pose2 &pose, std::mt19937_64 *rng) const
    {
        if (!pose.isFinite())
            throw std::invalid_argument("Lidar::scan: pose must be finite");
        if ((params_.noiseStddev > 0.0 || params_.dropoutProbability > 0.0) && rng == nullptr)
            throw std::invalid_argument("Lidar::scan: noise needs a random generator");
        Scan scan;
        scan.pose = Pose2(pose.x, pose.y, wrapAngle(pose.yaw));  // the scan's heading in OMPL's [-pi, pi)
        scan.maxRange = params_.range;
        scan.angles = beamAngles();
        const std::size_t n = scan.angles.size();
        const Eigen::Vector2d o = pose.position();
        std::vector<Eigen::Vector2d> directions(n);
        scan.ranges.resize(n);
        for (std::size_t k = 0; k < n; ++k)
        {
            directions[k] = unitVector(scan.pose.yaw + scan.angles[k]);
            scan.ranges[k] = castStatic(o, directions[k], params_.range);
        }
        // Each obstacle in range is tested only against the beams within its angular extent (plus one beam of
        // margin each side against rounding).
        const double first = scan.angles.front();
        const double step = n > 1 ? scan.angles[1] - scan.angles[0] : 2.0 * M_PI;
        for (const auto &shape : shapes_)
        {
            const Eigen::Vector2d rel = shape.bound.center - o;
            const double dist = rel.norm();
            if (dist - shape.bound.radius > params_.range)
                continue;
            auto test = [&](std::size_t k)
            { scan.ranges[k] = std::min(scan.ranges[k], castShape(shape, o, directions[k])); };
            if (dist <= shape.bound.radius)
            {
                for (std::size_t k = 0; k < n; ++k)
                    test(k);
                continue;
            }
            const double halfWidth = std::asin(shape.bound.radius / dist) + step;
            const double centre =
                std::fmod(std::atan2(rel.y(), rel.x()) - scan.pose.yaw - first + 4.0 * M_PI, 2.0 * M_PI);
            for (double shift : {-2.0 * M_PI, 0.0, 2.0 * M_PI})
            {
                const double lo = std::ceil((centre - halfWidth + shift) / step);
                const double hi = std::floor((centre + halfWidth + shift) / step);
                for (double k = std::max(lo, 0.0); k <= std::min(hi, static_cast<double>(n - 1)); k += 1.0)
                    test(static_cast<std::size_t>(k));
            }
        }
        std::normal_distribution<double> noise(0.0, params_.noiseStddev);
        std::bernoulli_distribution dropped(params_.dropoutProbability);
        for (auto &r : scan.ranges)
        {
            if (!(r <= params_.range))
            {
                r = kInf;
                continue;
            }
            if (params_.dropoutProbability > 0.0 && dropped(*rng))
            {
                r = kInf;
                continue;
            }
            if (params_.noiseStddev > 0.0)
                r = std::clamp(r + noise(*rng), 0.0, params_.range);
        }
        return scan;
    }

    std::vector<Eigen::Vector2d> sensorFrameHitPoints(const Scan &scan)
    {
        std::vector<Eigen::Vector2d> points;
        points.reserve(scan.size());
        for (std::size_t i = 0; i < scan.size(); ++i)
            if (scan.hit(i))
                points.push_back(scan.ranges[i] * unitVector(scan.angles[i]));
        return points;
    }
}  // namespace ompl_frtree
