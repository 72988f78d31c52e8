#ifndef OMPL_FRTREE_OPTIMIZATION_CORRIDOR_REFERENCE_
#define OMPL_FRTREE_OPTIMIZATION_CORRIDOR_REFERENCE_

#include <optional>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Pose2.h"
#include "ompl_frtree/optimization/CorridorOptimizer.h"
#include "ompl_frtree/optimization/Trajectory.h"

namespace ompl_frtree
{
    /** \brief How CorridorReference places its points and headings. */
    struct ReferenceOptions
    {
        bool reversible{true};     ///< headings are lines: a direction may be flipped by pi to avoid turning round
        double endClearance{0.2};  ///< the end point keeps this distance inside the last region (m)
        /** \brief A hand-over keeps the bisector heading at the intersection's centroid when the footprint fits the
            intersection there with this slack (m); otherwise the position (centroid or Chebyshev centre) and
            heading (within +-yawRange of the bisector, in yawStep steps) with the largest slack are taken. */
        double comfortSlack{0.05};
        double yawStep{M_PI / 36.0};  ///< heading search step (rad)
        double yawRange{M_PI / 2.0};  ///< heading search range (+-) around the bisector (rad)
        /** \brief A reference feasible by construction (omnidirectional robots): each hand-over at the heading
            nearest the one before where the footprint fits it with \e pivotClearance, and in each region the turn
            made in place where the footprint keeps that clearance at every heading of the turn (where the region
            is entered or left, else at the point farthest inside where it does, else in parts of 10 degrees), the
            rest pure translation. Regions are
            convex, so the whole reference lies in the corridor. CorridorReference::constructed() tells whether
            every hand-over and turn fitted. */
        bool pivot{false};
        double pivotClearance{0.0};  ///< the footprint's least slack along a pivoting reference (m)
    };

    /** \brief The reference path through a corridor Q_0..Q_{m-1} that seeds the optimization: the polyline
        start -> H_1 -> ... -> H_{m-1} -> end, where H_i is the problem's hand-over pose i when given, else a pose in
        Q_{i-1} n Q_i (its centroid, see ReferenceOptions::comfortSlack), and end is the goal position when one is
        fixed, else the target if it lies in Q_{m-1} with the end clearance, else the point where the segment
        towards the target leaves Q_{m-1} shrunk by that clearance. Segment i lies in Q_i (both of its end points
        do, and Q_i is convex), so the whole reference stays in the corridor. Each point carries an anchor heading:
        the start yaw, the hand-over heading (given, or the bisector of the adjacent segment directions unless a
        better fitting one was found), the last direction (or the goal yaw) at the end, unwrapped so that
        consecutive anchors differ by the smallest rotation. */
    class CorridorReference
    {
    public:
        /** \brief Build the reference for \e problem; its corridor must be non-empty with overlapping consecutive
            regions (CorridorOptimizer checks this first). */
        CorridorReference(const CorridorProblem &problem, const Footprint &footprint, const ReferenceOptions &options);

        /** \brief False iff a pivoting reference (ReferenceOptions::pivot) could not be built: a hand-over or a
            turn the footprint does not fit. Always true otherwise. */
        bool constructed() const { return constructed_; }

        /** \brief The polyline points (m + 1 of them for m regions). */
        const std::vector<Eigen::Vector2d> &points() const { return points_; }

        /** \brief Anchor yaw at each point (unwrapped). */
        const std::vector<double> &anchorYaws() const { return anchorYaws_; }

        /** \brief Total length (m). */
        double length() const;

        /** \brief Total absolute heading change between anchors (rad). */
        double totalRotation() const;

        /** \brief Nominal time of segment i: the longer of its length at \e speed and its anchor rotation at
            \e yawRate (s). */
        std::vector<double> segmentDurations(double speed, double yawRate) const;

        /** \brief Hand-over knots h_1 < ... < h_{m-1} for N = \e steps: knot h_i lies in Q_{i-1} and Q_i. Knots
            are distributed over the regions in proportion to \e durations (segmentDurations()), with
            1 <= h_1 and h_{m-1} <= N (N-1 when \e lastKnotFixed, since a fixed goal need not lie in Q_{m-2}).
            Needs steps >= m (m + 1 with a fixed last knot). */
        std::vector<int> handOverKnots(const std::vector<double> &durations, int steps, bool lastKnotFixed) const;

        /** \brief Region assignment of knots 0..N for the given hand-over knots. */
        static std::vector<RegionAssignment> assignment(const std::vector<int> &handOvers, int steps);

        /** \brief The reference sampled at knots 0..N: hand-over knot h_i at point i, the knots between two
            hand-overs evenly along the segment joining them; yaw interpolated linearly between anchors. */
        std::vector<Pose2> knots(const std::vector<int> &handOvers, int steps) const;

        /** \brief Elastic smoothing of the knot positions (headings untouched): \e sweeps times, each free knot
            moves to the midpoint of its neighbours (the last one, when free, towards \e target), projected into its
            assigned region(s) shrunk by \e clearance. It pulls the reference's corners tight, which is where the
            optimum lies, so the initial guess and the constraint filter start close to the solution. Knot 0 (and
            the last knot when \e lastFixed) stay. */
        static void smooth(std::vector<Pose2> &knots, const std::vector<RegionAssignment> &assignment,
                           const std::vector<ConvexPolygon> &corridor, const Eigen::Vector2d &target, bool lastFixed,
                           double clearance, int sweeps);

    private:
        /** \brief Refines hand-over i (point i + 1) so the footprint fits the intersection. */
        void fitHandOver(std::size_t i, const ConvexPolygon &intersection, const Footprint &footprint,
                         const ReferenceOptions &options);

        /** \brief Builds the pivoting reference (ReferenceOptions::pivot); false if a hand-over or turn does not
            fit. */
        bool buildPivoting(const CorridorProblem &problem, const Footprint &footprint, double clearance);

        /** \brief Leg i (in Q_i): point i, its turning poses, point i + 1. */
        std::vector<Pose2> leg(std::size_t i) const;

        /** \brief The pose at fraction \e t in [0, 1] of leg i. */
        Pose2 along(std::size_t i, double t) const;

        /** \brief The sum of \e cost(a, b) over the consecutive poses a, b of leg i. */
        template <typename StepCost>
        double legSum(std::size_t i, StepCost cost) const;

        std::vector<Eigen::Vector2d> points_;
        std::vector<double> anchorYaws_;
        std::vector<std::vector<Pose2>> turns_;  ///< per leg, the poses between its ends (pivoting only)
        double turnRadius_;                      ///< the footprint's circumscribed radius (m)
        bool constructed_{true};
    };
}  // namespace ompl_frtree

#endif
