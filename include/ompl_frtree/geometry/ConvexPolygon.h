#ifndef OMPL_FRTREE_GEOMETRY_CONVEX_POLYGON_
#define OMPL_FRTREE_GEOMETRY_CONVEX_POLYGON_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "ompl_frtree/geometry/Pose2.h"

namespace ompl_frtree
{
    class Footprint;

    /** \brief An axis-aligned box in the plane. */
    using Box2 = Eigen::AlignedBox2d;

    /** \brief A closed half-plane {x : normal . x <= offset}; \e normal has unit length once normalised. */
    struct HalfPlane
    {
        Eigen::Vector2d normal{1.0, 0.0};  ///< outward normal of the boundary line
        double offset{0.0};                ///< the boundary is {x : normal . x = offset}

        /** \brief The half-plane whose boundary passes through \e point with outward normal \e normal. */
        static HalfPlane through(const Eigen::Vector2d &point, const Eigen::Vector2d &normal);

        /** \brief offset - normal . p: positive inside, zero on the boundary, negative outside. */
        double slack(const Eigen::Vector2d &p) const { return offset - normal.dot(p); }
    };

    /** \brief Chebyshev centre and radius: the largest disc inside a polygon. */
    struct ChebyshevBall
    {
        Eigen::Vector2d center{0.0, 0.0};  ///< centre of the largest inscribed disc
        double radius{0.0};                ///< its radius (0 for an empty polygon)
    };

    /** \brief A pose of a footprint inside a polygon and its containment slack. */
    struct FootprintPlacement
    {
        Pose2 pose;                                              ///< the pose of the footprint
        double slack{-std::numeric_limits<double>::infinity()};  ///< smallest vertex slack there (m; >= 0: inside)
    };

    /** \brief A bounded convex polygon held both as an H-representation {x : A x <= b} (unit-length rows, no
        redundant row) and as its counter-clockwise vertices. Every constructor bounds the set by an explicit box,
        so an unbounded input never yields an unbounded polygon. An empty or degenerate (zero-area) set is
        represented by an empty polygon: no rows, no vertices, area 0. Inputs with NaN give an empty polygon. */
    class ConvexPolygon
    {
    public:
        /** \brief The empty polygon. */
        ConvexPolygon() = default;

        /** \brief The intersection of \e halfPlanes and the box \e bounds. Rows need not be normalised;
            zero-normal rows are ignored if satisfied and make the result empty if not. */
        static ConvexPolygon fromHalfPlanes(const std::vector<HalfPlane> &halfPlanes, const Box2 &bounds);

        /** \brief The convex hull of \e points (duplicates and collinear points allowed; fewer than three
            non-collinear points give the empty polygon). */
        static ConvexPolygon fromPoints(const std::vector<Eigen::Vector2d> &points);

        /** \brief An axis-aligned box. */
        static ConvexPolygon fromBox(const Box2 &box);

        /** \brief A rotated rectangle with the given centre, side lengths (along its own x and y) and yaw. */
        static ConvexPolygon fromOrientedBox(const Eigen::Vector2d &center, const Eigen::Vector2d &size, double yaw);

        /** \brief True iff the polygon has no interior. */
        bool isEmpty() const { return vertices_.size() < 3; }

        /** \brief The rows of the H-representation, one per edge, in the vertices' CCW edge order
            (row i supports the edge from vertex i to vertex i+1). */
        const std::vector<HalfPlane> &halfPlanes() const { return halfPlanes_; }

        /** \brief The matrix A of {x : A x <= b}. */
        Eigen::MatrixX2d A() const;

        /** \brief The vector b of {x : A x <= b}. */
        Eigen::VectorXd b() const;

        /** \brief Vertices in counter-clockwise order, no repeats, no collinear vertices. */
        const std::vector<Eigen::Vector2d> &vertices() const { return vertices_; }

        /** \brief Area (shoelace formula). */
        double area() const { return area_; }

        /** \brief The minimum width: the smallest distance between two parallel supporting lines (attained with one
            line through an edge, so the smallest over edges of the farthest vertex from the edge's line). 0 when
            empty. */
        double minimumWidth() const;

        /** \brief The geometric centre C(Q): the area centroid. Undefined (zero vector) when empty. */
        const Eigen::Vector2d &centroid() const { return centroid_; }

        /** \brief The axis-aligned bounding box of the vertices (empty box when the polygon is empty). */
        Box2 boundingBox() const;

        /** \brief Chebyshev centre and radius (the largest inscribed disc); radius 0 when empty. */
        ChebyshevBall chebyshevBall() const;

        /** \brief The smallest row slack min_i (b_i - a_i . p): the distance to the nearest edge line,
            positive inside. Returns -infinity when empty. */
        double slack(const Eigen::Vector2d &p) const;

        /** \brief True iff \e p satisfies every row up to \e tolerance (slack >= -tolerance). */
        bool contains(const Eigen::Vector2d &p, double tolerance = 1e-9) const { return slack(p) >= -tolerance; }

        /** \brief The point of this polygon nearest \e p (\e p itself when inside). Throws std::invalid_argument
            when the polygon is empty. */
        Eigen::Vector2d nearestPoint(const Eigen::Vector2d &p) const;

        /** \brief True iff \e p lies strictly inside (slack > tolerance). */
        bool containsStrictly(const Eigen::Vector2d &p, double tolerance = 1e-9) const { return slack(p) > tolerance; }

        /** \brief The intersection with \e other (possibly empty). */
        ConvexPolygon intersection(const ConvexPolygon &other) const;

        /** \brief True iff the intersection with \e other has an interior of area greater than \e minArea. */
        bool overlaps(const ConvexPolygon &other, double minArea = 1e-9) const;

        /** \brief The smallest slack of the footprint's vertices at \e pose: >= 0 iff the whole footprint
            (a convex polygon) lies inside. -infinity when this polygon is empty. */
        double footprintSlack(const Footprint &footprint, const Pose2 &pose) const;

        /** \brief True iff the footprint at \e pose lies inside up to \e tolerance. */
        bool containsFootprint(const Footprint &footprint, const Pose2 &pose, double tolerance = 1e-9) const;

        /** \brief The rows a position p must satisfy for \e footprint at heading \e yaw to lie inside with
            \e clearance to spare: this polygon's rows shrunk by the turned footprint's support and the clearance
            (a_j . p <= b_j - max_i a_j . R v_i - clearance). */
        std::vector<HalfPlane> footprintPositionRows(const Footprint &footprint, double yaw,
                                                     double clearance = 0.0) const;

        /** \brief The placement of \e footprint inside this polygon with the largest slack, searched over
            \e yawSamples evenly spaced headings (and exactly at each heading, the best position: the Chebyshev
            centre of the polygon shrunk by the rotated footprint's support). Returns slack -infinity when the
            footprint fits at no sampled heading. */
        FootprintPlacement bestFootprintPlacement(const Footprint &footprint, int yawSamples = 36) const;

        /** \brief As above, and also at each of \e moreYaws (e.g. headings along this polygon's edges: a long robot
            fits a strip only along it); a sampled heading wins a tie. */
        FootprintPlacement bestFootprintPlacement(const Footprint &footprint, int yawSamples,
                                                  const std::vector<double> &moreYaws) const;

        /** \brief The headings both ways along each edge (rad, two per edge, in vertex order): where a long
            footprint fits a strip, it fits along these, within a few degrees. */
        std::vector<double> edgeHeadings() const;

        /** \brief This polygon grown by \e distance (m, >= 0) on every side: every row moved outward, so the
            corners stay sharp (a superset of every point within \e distance). Empty stays empty. */
        ConvexPolygon inflated(double distance) const;

        /** \brief This polygon mapped by the rigid motion \e pose (body frame to world frame). */
        ConvexPolygon transformed(const Pose2 &pose) const;

    private:
        /** \brief Build from CCW vertices already known to be convex; derives rows, area and centroid. */
        static ConvexPolygon fromConvexVertices(std::vector<Eigen::Vector2d> vertices);

        std::vector<HalfPlane> halfPlanes_;
        std::vector<Eigen::Vector2d> vertices_;
        double area_{0.0};
        Eigen::Vector2d centroid_{0.0, 0.0};
    };
}  // namespace ompl_frtree

#endif
