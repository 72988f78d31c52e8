#ifndef OMPL_FRTREE_DECOMPOSITION_SEEN_FREE_AREA_
#define OMPL_FRTREE_DECOMPOSITION_SEEN_FREE_AREA_

#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    /** \brief Everything a navigation has seen free so far: the union of what each of its scans saw free
        (seesFreeDisc) and of the places the robot stood on when it took them (free because it stood there, seen
        or not), inside the world's bounds. With a limited field of view the free regions are built from a few
        recent views; this is the last word on where the robot may go: a motion whose footprint leaves it would
        enter space no scan looked at (behind the sensor, past the bounds), where an obstacle can hide. */
    class SeenFreeArea
    {
    public:
        /** \brief An empty area inside \e bounds; \e margin (m): a point counts as seen free when the disc of this
            radius about it does; \e sampleSpacing (m): footprints are checked at points this far apart along
            their edges and twice as far inside. Throws std::invalid_argument when the bounds are empty or a
            value is not positive and finite. */
        SeenFreeArea(const Box2 &bounds, double margin = 0.01, double sampleSpacing = 0.03);

        /** \brief Forgets every scan and place. */
        void clear();

        /** \brief Adds what \e scan saw free and \e place, where the robot stood then. */
        void add(const Scan &scan, const ConvexPolygon &place);

        /** \brief Adds \e place as free without a scan (e.g. what a planner assumes free about the start). */
        void addPlace(const ConvexPolygon &place);

        /** \brief True iff \e point is inside the bounds and inside a place (its boundary included), or seen free
            by a scan. */
        bool contains(const Eigen::Vector2d &point) const;

        /** \brief True iff every check point of \e footprint at \e pose is contained (see the constructor). */
        bool containsFootprint(const Footprint &footprint, const Pose2 &pose) const;

        /** \brief The index of the first pose of \e path at which \e footprint is not contained
            (containsFootprint), or path.size() if there is none. */
        std::size_t firstPoseOutside(const Footprint &footprint, const std::vector<Pose2> &path) const;

        /** \brief Number of scans and places added. */
        std::size_t size() const { return views_.size(); }

    private:
        struct View
        {
            Scan scan;
            ConvexPolygon place;
        };
        /** \brief The body-frame check points of \e footprint (cached for the last footprint asked about). */
        const std::vector<Eigen::Vector2d> &checkPoints(const Footprint &footprint) const;

        Box2 bounds_;
        double margin_;
        double spacing_;
        std::vector<View> views_;
        mutable std::vector<Eigen::Vector2d> cachedVertices_;
        mutable std::vector<Eigen::Vector2d> cachedPoints_;
    };
}  // namespace ompl_frtree

#endif
