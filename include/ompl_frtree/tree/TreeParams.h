#ifndef OMPL_FRTREE_TREE_TREE_PARAMS_
#define OMPL_FRTREE_TREE_TREE_PARAMS_

#include <cmath>

namespace ompl_frtree
{
    /** \brief Parameters of the tree of free regions: pruning (Algorithm 1) and the visited / dead-end regions
        V and D that both Algorithm 1 and Algorithm 2 consult. */
    struct TreeParams
    {
        /** \brief A child whose direction deviates from the robot's travel direction by more than this is
            pruned as backward exploration (rad). 3 pi / 4: the authors drop children within about 45 degrees of
            reversing the travel direction. pi disables the test. */
        double backwardAngle{3.0 * M_PI / 4.0};

        /** \brief Surviving siblings whose directions are closer than this are merged: only the preferred one
            (goal direction first, then the longer free length) stays (rad). 0.7227 = acos(0.75), about 41
            degrees, the authors' threshold. 0 disables merging. */
        double siblingMergeAngle{0.7227};

        /** \brief At most this many guide children per view (ExpansionView::nextGuideWay): the first way, then
            the next while the last fails a test of the footprint. At least 1. */
        int maxGuides{3};

        /** \brief Half-size of the square seed region added to V at a chosen node's replan point (clipped to
            the node's Q_B, which is known free) (m). Small: it marks a place, not an area. */
        double visitedSeedHalfSize{0.3};

        /** \brief Half-size of the square inside which the seed region of a dead node grows, against the
            obstacle points seen there, before it joins D (m). Larger than the visited one: it covers the
            dead-end area around the node. */
        double deadSeedHalfSize{1.0};

        /** \brief A region or a consecutive intersection with an area below this factor times the footprint's
            area is too small for the robot (paper: smaller than the robot's volume). */
        double areaSafetyFactor{1.0};

        /** \brief Also apply the area and region width tests to Q_B ∩ Q_C (the paper's literal rule). Off by
            default: the motion of a cycle ends at C(Q_B), so the robot must fit in Q_A, Q_A ∩ Q_B and Q_B; beyond
            that, Q_C must have room for it and the passage from Q_B into Q_C must be wide enough, but Q_B ∩ Q_C
            itself need not hold the footprint, because the next cycle builds new regions from C(Q_B). With a wall
            gap just ahead, Q_B ∩ Q_C is short along the way (Q_B stops at the wall) though the gap is passable:
            a 0.6 m gap 2 m ahead gives it 0.22 m^2, less than the 0.24 m^2 of a 0.6 x 0.4 m robot. */
        bool pruneByFurthestIntersection{false};

        /** \brief Test only what the drive to C(Q_B) needs: Q_A and Q_B must have room for the footprint (the area
            and region width tests), the hand-over Q_A ∩ Q_B is left to the traversability check
            (DynamicTreeUpdate::setTraversabilityCheck), which bridges it where it can, and Q_B ∩ Q_C and Q_C to the
            cycles after (they are only the view ahead). Without a traversability check every test applies. Off by
            default (the paper's rules); the planner turns it on when it expands a node again with the tree
            exhausted. */
        bool onlyTheDrive{false};
        /** \brief Test a node against V and D at C(Q_C), where its direction leads, instead of at its replan point
            (the paper's rule). The global choice moves the robot across the whole tree, so V covers places that
            open nodes only pass through on their way somewhere new. */
        bool historyAtFurthestRegion{false};

        /** \brief Extra width, beyond the footprint's minimum width, a narrow passage must offer (m). */
        double passageClearance{0.0};

        /** \brief Also prune a child when a region or a consecutive intersection is narrower (minimum width
            between parallel supporting lines) than the footprint's minimum width: a necessary condition for the
            footprint to fit inside, checked in addition to the paper's area test. */
        bool pruneByRegionWidth{true};

        /** \brief Spacing of the points filled in along shadow edges and the range arc of a scan
            (visibleBoundaryPoints) when regions are built from it (m). */
        double boundarySpacing{0.03};

        /** \brief Hits move towards the sensor by this share of the gap between beams at their range before the
            boundary is filled in (visibleBoundaryPoints' beamGapShare): the clearance a corner between two beams
            needs, growing with the range; above 0 shadow edges also keep the nearer range up to the farther
            beam's ray. 0: none (the paper). */
        double beamGapShare{0.0};

        /** \brief Numerical tolerance: a vertex of an intersection closer than this to both boundaries is a
            crossing point of the two boundaries (m). */
        double boundaryTolerance{1e-7};

        /** \brief Throws std::invalid_argument naming the first invalid field (negative, non-finite, or a
            backward angle outside (0, pi]). */
        void validate() const;
    };
}  // namespace ompl_frtree

#endif
