#include "ompl_frtree/perception/FeaturePointExtractor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    namespace
    {
        // A chord shorter than this (m) means the window folded onto itself.
        constexpr double kMinChord = 1e-12;

        void check(bool ok, const std::string &field, const std::string &rule, double value)
        {
            require(ok, "FeaturePointParams::" + field, rule, value);
        }

        // The order in which candidates are kept: edges (nearest first), then corners (sharpest first).
        bool keptBefore(const FeaturePoint &a, const FeaturePoint &b)
        {
            if (a.edge != b.edge)
                return a.edge;
            if (a.edge)
                return a.range < b.range || (a.range == b.range && a.beam < b.beam);
            return a.smoothness > b.smoothness || (a.smoothness == b.smoothness && a.beam < b.beam);
        }
    }  // namespace

    FeaturePointExtractor::FeaturePointExtractor(const FeaturePointParams &params) : params_(params)
    {
        check(params.window >= 1, "window", "must be >= 1", params.window);
        check(params.minWindow >= 1 && params.minWindow <= params.window, "minWindow", "must be in [1, window]",
              params.minWindow);
        check(params.smoothnessThreshold > 0.0 && std::isfinite(params.smoothnessThreshold), "smoothnessThreshold",
              "must be positive and finite", params.smoothnessThreshold);
        check(params.maxPoints >= 0, "maxPoints", "must be >= 0", params.maxPoints);
        check(params.suppressionRadius >= 0.0 && std::isfinite(params.suppressionRadius), "suppressionRadius",
              "must be finite and >= 0", params.suppressionRadius);
        ScanTopology::validate(params.discontinuity, "FeaturePointParams::discontinuity");
    }

    int FeaturePointExtractor::continuousRun(const ScanTopology &topology, std::size_t beam, bool forward) const
    {
        // A window must not wrap onto itself on a short full-circle scan.
        const int limit = std::min(params_.window, static_cast<int>((topology.size() - 1) / 2));
        int run = 0;
        std::size_t i = beam;
        while (run < limit)
        {
            const std::size_t j = forward ? topology.next(i) : topology.prev(i);
            if (j == ScanTopology::npos || topology.link(forward ? i : j) != BeamLink::Continuous)
                break;
            i = j;
            ++run;
        }
        return run;
    }

    double FeaturePointExtractor::smoothness(const ScanTopology &topology, const std::vector<Eigen::Vector2d> &points,
                                             std::size_t beam) const
    {
        if (!topology.hit(beam))
            return std::numeric_limits<double>::quiet_NaN();
        if (topology.isEdge(beam))
            return std::numeric_limits<double>::infinity();
        const int w = std::min(continuousRun(topology, beam, true), continuousRun(topology, beam, false));
        if (w < params_.minWindow)
            return std::numeric_limits<double>::quiet_NaN();
        const Eigen::Vector2d &p = points[beam];
        Eigen::Vector2d sum(0.0, 0.0);
        std::size_t after = beam, before = beam;
        for (int j = 0; j < w; ++j)
        {
            after = topology.next(after);
            before = topology.prev(before);
            sum += points[after] + points[before] - 2.0 * p;
        }
        const Eigen::Vector2d chord = points[after] - points[before];
        const double length = chord.norm();
        if (length < kMinChord)
            return sum.norm() < kMinChord ? 0.0 : std::numeric_limits<double>::infinity();
        const Eigen::Vector2d normal(-chord.y() / length, chord.x() / length);
        return 2.0 * std::abs(normal.dot(sum)) / ((w + 1) * length);
    }

    std::vector<FeaturePoint> FeaturePointExtractor::extract(const Scan &scan) const
    {
        const ScanTopology topology(scan, params_.discontinuity);
        const std::size_t n = topology.size();
        std::vector<Eigen::Vector2d> points(n);
        for (std::size_t i = 0; i < n; ++i)
            points[i] = scan.endpoint(i);

        std::vector<FeaturePoint> candidates;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double c = smoothness(topology, points, i);
            if (!(c > params_.smoothnessThreshold))  // also rejects NaN
                continue;
            FeaturePoint f;
            f.beam = i;
            f.point = points[i];
            f.angle = topology.angle(i);
            f.range = scan.ranges[i];
            f.smoothness = c;
            f.edge = std::isinf(c);
            candidates.push_back(f);
        }
        std::sort(candidates.begin(), candidates.end(), keptBefore);

        // Greedy neighbour suppression in priority order. Edges are the scan's topology (the two sides of a
        // one-beam hole are a few cm apart), so an edge suppresses corners but never another edge.
        const double r2 = params_.suppressionRadius * params_.suppressionRadius;
        std::vector<FeaturePoint> kept;
        for (const auto &c : candidates)
        {
            if (static_cast<int>(kept.size()) >= params_.maxPoints)
                break;
            const bool suppressed = std::any_of(
                kept.begin(), kept.end(),
                [&](const FeaturePoint &k) { return !(c.edge && k.edge) && (k.point - c.point).squaredNorm() < r2; });
            if (!suppressed)
                kept.push_back(c);
        }
        std::sort(kept.begin(), kept.end(),
                  [](const FeaturePoint &a, const FeaturePoint &b) { return a.beam < b.beam; });
        return kept;
    }
}  // namespace ompl_frtree
