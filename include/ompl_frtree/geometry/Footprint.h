#ifndef OMPL_FRTREE_GEOMETRY_FOOTPRINT_
#define OMPL_FRTREE_GEOMETRY_FOOTPRINT_

#include <string>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Pose2.h"

namespace ompl_frtree
{
    /** \brief The robot's exact shape: a convex polygon in the body frame (origin = the pose's reference point).
        Constructors throw std::invalid_argument for a non-convex, degenerate, too small (area below kMinimumArea) or
        non-finite shape, with the reason isValidShape gives. */
    class Footprint
    {
    public:
        /** \brief The smallest footprint area accepted (m^2, a 1 mm square): below it the planner's geometric
            tolerances (micrometres) are no longer small against the robot. */
        static constexpr double kMinimumArea = 1e-6;

        /** \brief A convex polygon given by its body-frame vertices (either orientation; reordered CCW). */
        explicit Footprint(const std::vector<Eigen::Vector2d> &bodyVertices);

        /** \brief A box of \e length along the body x axis and \e width along y, centred at the origin. */
        static Footprint box(double length, double width);

        /** \brief This footprint with every edge moved out by \e clearance (m, >= 0): it contains every point
            within \e clearance of the footprint, so a pose free for it keeps that clearance. Throws
            std::invalid_argument for a negative or non-finite clearance. */
        Footprint grown(double clearance) const;

        /** \brief The body-frame polygon. */
        const ConvexPolygon &polygon() const { return polygon_; }

        /** \brief Body-frame vertices, CCW. */
        const std::vector<Eigen::Vector2d> &vertices() const { return polygon_.vertices(); }

        /** \brief World-frame vertices at \e pose. */
        std::vector<Eigen::Vector2d> verticesAt(const Pose2 &pose) const;

        /** \brief The footprint as a world-frame polygon at \e pose. */
        ConvexPolygon polygonAt(const Pose2 &pose) const;

        /** \brief Area. */
        double area() const { return polygon_.area(); }

        /** \brief Minimum width: the smallest distance between two parallel supporting lines, i.e. the narrowest
            gap the robot can pass in some posture (0.4 for a 0.6 x 0.4 box). */
        double minimumWidth() const { return minimumWidth_; }

        /** \brief Twice the distance from the body origin to the nearest edge (0 when the origin is not inside): no
            chord of the footprint through the origin is shorter, so the origin cannot pass between two obstacle
            points nearer than this (0.4 for a 0.6 x 0.4 box centred at the origin). */
        double originChordBound() const { return originChordBound_; }

        /** \brief Distance from the body origin to the farthest vertex. */
        double circumscribedRadius() const { return circumscribedRadius_; }

        /** \brief True iff \e vertices describe a valid footprint; otherwise \e why says what is wrong. */
        static bool isValidShape(const std::vector<Eigen::Vector2d> &vertices, std::string *why = nullptr);

    private:
        ConvexPolygon polygon_;
        double minimumWidth_{0.0};
        double circumscribedRadius_{0.0};
        double originChordBound_{0.0};
    };
}  // namespace ompl_frtree

#endif
