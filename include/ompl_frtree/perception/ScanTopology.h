#ifndef OMPL_FRTREE_PERCEPTION_SCAN_TOPOLOGY_
#define OMPL_FRTREE_PERCEPTION_SCAN_TOPOLOGY_

#include <cstddef>
#include <vector>

#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    /** \brief When two neighbouring beams do not see one continuous surface. */
    struct DiscontinuityParams
    {
        /** \brief Two hits are a depth jump when their ranges differ by more than this fraction of the nearer
            range and by more than depthJumpMin. The relative part keeps oblique walls (whose neighbouring ranges
            differ by about r tan(incidence) dtheta) continuous up to ~85 degrees of incidence at 0.5 deg beams. */
        double depthJumpRatio{0.15};
        /** \brief Absolute part of the depth jump test (m): below it, range noise and close walls never jump. */
        double depthJumpMin{0.25};
        /** \brief Neighbouring beams further apart in angle than this (rad) have unseen space between them,
            which counts as free (a point set from a real sensor has no beams where nothing returned). */
        double maxBeamGap{0.1};
    };

    /** \brief How two neighbouring beams relate. */
    enum class BeamLink
    {
        Continuous,  ///< both hit one surface
        DepthJump,   ///< both hit, at ranges that jump (a shadow edge between them)
        Free,        ///< at least one has no return, or they are more than maxBeamGap apart: free space between
        None         ///< no neighbour (the end of a limited field of view)
    };

    /** \brief The neighbourhood structure of a scan shared by feature and direction extraction: beam order with
        wrap-around for a full circle, links between neighbouring beams, and free range lookup by angle. */
    class ScanTopology
    {
    public:
        /** \brief "No such beam". */
        static constexpr std::size_t npos = static_cast<std::size_t>(-1);

        /** \brief Analyses \e scan, which must outlive this object. Throws std::invalid_argument (see validate())
            for a malformed scan or invalid \e params. */
        ScanTopology(const Scan &scan, const DiscontinuityParams &params);

        /** \brief Throws std::invalid_argument naming the field when \e scan is malformed: angles and ranges of
            different sizes, non-finite pose, maxRange not positive and finite, angles not finite, decreasing or
            spanning more than 2 pi, a NaN or negative range. */
        static void validate(const Scan &scan);

        /** \brief Throws std::invalid_argument naming the field when \e params are invalid; \e owner prefixes
            the field name (e.g. "FeaturePointParams::discontinuity"). */
        static void validate(const DiscontinuityParams &params, const char *owner);

        /** \brief The scan. */
        const Scan &scan() const { return scan_; }

        /** \brief Number of beams. */
        std::size_t size() const { return links_.size(); }

        /** \brief True iff the beams cover the whole circle, so the last beam neighbours the first. */
        bool fullCircle() const { return fullCircle_; }

        /** \brief The next beam counter-clockwise, or npos at the end of a limited field of view. */
        std::size_t next(std::size_t i) const
        {
            return i + 1 < size() ? i + 1 : (fullCircle_ && size() > 1 ? 0 : npos);
        }

        /** \brief The next beam clockwise, or npos at the start of a limited field of view. */
        std::size_t prev(std::size_t i) const
        {
            return i > 0 ? i - 1 : (fullCircle_ && size() > 1 ? size() - 1 : npos);
        }

        /** \brief True iff beam \e i has a return. */
        bool hit(std::size_t i) const { return scan_.hit(i); }

        /** \brief The free distance along beam \e i: its range, or maxRange for no return. */
        double range(std::size_t i) const { return hit(i) ? scan_.ranges[i] : scan_.maxRange; }

        /** \brief World-frame angle of beam \e i. */
        double angle(std::size_t i) const { return scan_.worldAngle(i); }

        /** \brief The link between beam \e i and next(i). */
        BeamLink link(std::size_t i) const { return links_[i]; }

        /** \brief True iff beam \e i is a hit whose neighbour (either side) is not on the same surface: the end
            of a surface next to free space or a depth jump. */
        bool isEdge(std::size_t i) const;

        /** \brief Counter-clockwise angle from beam \e i to next(i), in [0, 2 pi) (0 if there is no next). */
        double angularStep(std::size_t i) const;

        /** \brief The free distance toward world angle \e angle: the smallest range() over the beams within
            \e halfAngle of it, or over the two beams bracketing it when none is that close. 0 outside a limited
            field of view (the sensor saw nothing there). */
        double freeRange(double angle, double halfAngle) const;

    private:
        /** \brief Classifies the pair of neighbouring beams i, j. */
        BeamLink classify(std::size_t i, std::size_t j) const;

        /** \brief Sensor-frame angle of world angle \e a, shifted into [angles.front(), angles.front() + 2 pi). */
        double sensorAngle(double a) const;

        /** \brief min(current, range of beams with sensor angle in [lo, hi]). */
        double minRangeIn(double lo, double hi, double current) const;

        const Scan &scan_;
        DiscontinuityParams params_;
        bool fullCircle_{false};
        std::vector<BeamLink> links_;
    };
}  // namespace ompl_frtree

#endif
