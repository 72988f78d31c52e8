#include "ompl_frtree/world/CollisionChecker.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "ompl_frtree/geometry/Segment.h"

namespace ompl_frtree
{
    namespace
    {
        using Points = std::vector<Eigen::Vector2d>;
        constexpr double kInf = std::numeric_limits<double>::infinity();
        // Relative tolerance for recognising right angles in a rectangular footprint.
        constexpr double kRightAngle = 1e-9;

        fcl::Transform3d planarTransform(const Eigen::Vector2d &position, double yaw)
        {
            fcl::Transform3d t = fcl::Transform3d::Identity();
            t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            t.translation() << position.x(), position.y(), 0.0;
            return t;
        }

        /** A CCW convex polygon as the vertex and face lists of a vertical prism centred on z = 0. */
        struct PrismMesh
        {
            std::shared_ptr<const std::vector<fcl::Vector3d>> vertices;
            std::shared_ptr<const std::vector<int>> faces;
            int numFaces{0};
        };

        PrismMesh prismMesh(const Points &ccw, double height)
        {
            const int n = static_cast<int>(ccw.size());
            auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
            for (double z : {-0.5 * height, 0.5 * height})
                for (const auto &p : ccw)
                    vertices->emplace_back(p.x(), p.y(), z);
            // FCL faces: a count then the indices, counter-clockwise seen from outside.
            auto faces = std::make_shared<std::vector<int>>();
            faces->push_back(n);
            for (int i = n - 1; i >= 0; --i)
                faces->push_back(i);  // bottom, seen from below
            faces->push_back(n);
            for (int i = 0; i < n; ++i)
                faces->push_back(n + i);  // top
            for (int i = 0; i < n; ++i)
            {
                const int j = (i + 1) % n;
                faces->insert(faces->end(), {4, i, j, n + j, n + i});
            }
            return {vertices, faces, n + 2};
        }

        /** A rectangle given by centre, side lengths and yaw. */
        struct Rectangle
        {
            Eigen::Vector2d center;
            Eigen::Vector2d size;
            double yaw;
        };

        std::optional<Rectangle> asRectangle(const Points &v)
        {
            if (v.size() != 4)
                return std::nullopt;
            for (std::size_t i = 0; i < 4; ++i)
            {
                const Eigen::Vector2d a = v[(i + 1) % 4] - v[i], b = v[(i + 2) % 4] - v[(i + 1) % 4];
                if (std::abs(a.dot(b)) > kRightAngle * a.norm() * b.norm())
                    return std::nullopt;
            }
            const Eigen::Vector2d side = v[1] - v[0];
            return Rectangle{0.5 * (v[0] + v[2]), {side.norm(), (v[2] - v[1]).norm()}, std::atan2(side.y(), side.x())};
        }

        /** The footprint as FCL geometry. A fresh geometry is made per query because constructing an
            fcl::CollisionObject writes into its geometry, which would race between threads. */
        class FootprintShape
        {
        public:
            FootprintShape(const Points &bodyCcw, double height)
                : rectangle_(asRectangle(bodyCcw)), height_(height), mesh_(prismMesh(bodyCcw, height))
            {
            }

            std::shared_ptr<fcl::CollisionGeometryd> geometry() const
            {
                if (rectangle_)
                    return std::make_shared<fcl::Boxd>(rectangle_->size.x(), rectangle_->size.y(), height_);
                return std::make_shared<fcl::Convexd>(mesh_.vertices, mesh_.numFaces, mesh_.faces);
            }

            fcl::Transform3d transformAt(const Pose2 &pose) const
            {
                if (rectangle_)
                    return planarTransform(pose.transform(rectangle_->center), pose.yaw + rectangle_->yaw);
                return planarTransform(pose.position(), pose.yaw);
            }

        private:
            std::optional<Rectangle> rectangle_;
            double height_;
            PrismMesh mesh_;
        };

        Points inflate(const ConvexPolygon &polygon, double margin)
        {
            std::vector<HalfPlane> rows = polygon.halfPlanes();
            for (auto &h : rows)
                h.offset += margin;
            Box2 box = polygon.boundingBox();
            box.extend(box.min() - Eigen::Vector2d::Constant(2.0 * margin + 1.0));
            box.extend(box.max() + Eigen::Vector2d::Constant(2.0 * margin + 1.0));
            return ConvexPolygon::fromHalfPlanes(rows, box).vertices();
        }

        // Largest gap between the projections of a and b onto the edge normals of a (CCW).
        double separationAlongEdges(const Points &a, const Points &b)
        {
            double best = -kInf;
            for (std::size_t i = 0; i < a.size(); ++i)
            {
                const Eigen::Vector2d e = a[(i + 1) % a.size()] - a[i];
                const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
                const double edge = n.dot(a[i]);
                double nearest = kInf;
                for (const auto &q : b)
                    nearest = std::min(nearest, n.dot(q) - edge);
                best = std::max(best, nearest);
            }
            return best;
        }

        /** Exact signed distance between two CCW convex polygons: the distance when disjoint, minus the
            penetration depth (smallest overlap over all edge normals) when they overlap. */
        double convexSignedDistance(const Points &a, const Points &b)
        {
            const double separation = std::max(separationAlongEdges(a, b), separationAlongEdges(b, a));
            if (separation <= 0.0)
                return separation;
            double best = kInf;
            for (int pass = 0; pass < 2; ++pass)
            {
                const Points &p = pass == 0 ? a : b, &q = pass == 0 ? b : a;
                for (const auto &v : p)
                    for (std::size_t i = 0; i < q.size(); ++i)
                        best = std::min(best, pointSegmentDistance(v, q[i], q[(i + 1) % q.size()]));
            }
            return best;
        }

        Points boxCorners(const Box2 &b)
        {
            return {b.min(), {b.max().x(), b.min().y()}, b.max(), {b.min().x(), b.max().y()}};
        }

        Box2 boundsOf(const Points &points)
        {
            Box2 box;
            for (const auto &p : points)
                box.extend(p);
            return box;
        }

        /** The grid cells overlapping a box, clamped to the grid. */
        struct CellWindow
        {
            int row0, row1, col0, col1;
            bool empty() const { return row0 > row1 || col0 > col1; }
        };

        CellWindow cellsNear(const OccupancyGrid &grid, const Box2 &region)
        {
            auto index = [&](double v, double origin, int count)
            {
                const double cell = std::floor((v - origin) / grid.resolution);
                return static_cast<int>(std::clamp(cell, -1.0, static_cast<double>(count)));
            };
            CellWindow w{index(region.min().y(), grid.origin.y(), grid.height),
                         index(region.max().y(), grid.origin.y(), grid.height),
                         index(region.min().x(), grid.origin.x(), grid.width),
                         index(region.max().x(), grid.origin.x(), grid.width)};
            w.row0 = std::max(w.row0, 0);
            w.col0 = std::max(w.col0, 0);
            w.row1 = std::min(w.row1, grid.height - 1);
            w.col1 = std::min(w.col1, grid.width - 1);
            return w;
        }

        Box2 cellBox(const OccupancyGrid &grid, int row, int col)
        {
            const Eigen::Vector2d lo = grid.origin + grid.resolution * Eigen::Vector2d(col, row);
            return {lo, lo + Eigen::Vector2d::Constant(grid.resolution)};
        }

        // Broad-phase callbacks.
        struct CollideData
        {
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            bool stopAtFirst{true};
        };

        bool collideCallback(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *data)
        {
            auto *d = static_cast<CollideData *>(data);
            fcl::collide(a, b, d->request, d->result);
            return d->stopAtFirst && d->result.isCollision();
        }

        struct DistanceData
        {
            fcl::DistanceRequestd request;
            double minDistance{kInf};
        };

        bool distanceCallback(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *data, double &dist)
        {
            auto *d = static_cast<DistanceData *>(data);
            fcl::DistanceResultd result;
            fcl::distance(a, b, d->request, result);
            d->minDistance = std::min(d->minDistance, result.min_distance);
            dist = d->minDistance;
            return dist <= 0.0;
        }

        // Prism height: taller than any 2D penetration can be deep, so FCL never resolves overlap through z.
        double extrusionHeight(const World &world, const Footprint &footprint)
        {
            double extent = world.bounds().diagonal().norm() + 2.0 * footprint.circumscribedRadius();
            for (const auto &o : world.obstacles())
            {
                const BoundingCircle c = boundingCircle(o);
                extent = std::max(extent, (c.center - world.bounds().center()).norm() + c.radius);
            }
            return 2.0 * extent + 1.0;
        }

        std::unique_ptr<fcl::CollisionObjectd> makeObstacleObject(const Obstacle &obstacle, double height)
        {
            if (const auto *c = std::get_if<CircleObstacle>(&obstacle))
                return std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(c->radius),
                                                               planarTransform(c->center, 0.0));
            if (const auto *b = std::get_if<BoxObstacle>(&obstacle))
                return std::make_unique<fcl::CollisionObjectd>(
                    std::make_shared<fcl::Boxd>(b->size.x(), b->size.y(), height), planarTransform(b->center, b->yaw));
            const PrismMesh mesh = prismMesh(std::get<PolygonObstacle>(obstacle).polygon.vertices(), height);
            return std::make_unique<fcl::CollisionObjectd>(
                std::make_shared<fcl::Convexd>(mesh.vertices, mesh.numFaces, mesh.faces), fcl::Transform3d::Identity());
        }

        const World &validated(const World &world)
        {
            world.validate();
            return world;
        }
    }  // namespace

    struct CollisionChecker::Impl
    {
        Impl(const World &w, const Footprint &f, const CollisionParams &p)
            : world(validated(w)),
              footprint(f),
              params(p),
              height(extrusionHeight(w, f)),
              exactShape(f.vertices(), height),
              inflatedShape(inflate(f.polygon(), p.contactTolerance), height)
        {
            if (!(p.contactTolerance >= 0.0) || !std::isfinite(p.contactTolerance))
                throw std::invalid_argument("CollisionParams::contactTolerance must be finite and >= 0");
            if (!(p.maxMotionSamples >= 1.0))
                throw std::invalid_argument("CollisionParams::maxMotionSamples must be >= 1");
            std::vector<fcl::CollisionObjectd *> raw;
            for (const auto &o : world.obstacles())
            {
                objects.push_back(makeObstacleObject(o, height));
                raw.push_back(objects.back().get());
            }
            manager.registerObjects(raw);
            manager.setup();
        }

        /** Smallest distance from a footprint vertex to a wall: negative when a vertex is outside the bounds.
            The footprint is convex, so this is its exact signed distance to the walls. */
        double wallSlack(const Points &vertices) const
        {
            const Box2 &b = world.bounds();
            double slack = kInf;
            for (const auto &v : vertices)
                slack = std::min(
                    {slack, v.x() - b.min().x(), b.max().x() - v.x(), v.y() - b.min().y(), b.max().y() - v.y()});
            return slack;
        }

        bool obstaclesHit(const Pose2 &pose) const
        {
            if (objects.empty())
                return false;
            fcl::CollisionObjectd query(inflatedShape.geometry(), inflatedShape.transformAt(pose));
            CollideData data;
            manager.collide(&query, &data, collideCallback);
            return data.result.isCollision();
        }

        /** Signed distance to the occupied cells within \e reach of the footprint's bounding box (reach >= 0);
            returns early once a cell at or below \e stopBelow is found. */
        double gridSignedDistance(const Points &vertices, double reach, double stopBelow) const
        {
            if (!world.grid())
                return kInf;
            const OccupancyGrid &grid = *world.grid();
            const Box2 box = boundsOf(vertices);
            const Eigen::Vector2d margin = Eigen::Vector2d::Constant(std::max(0.0, reach));
            const CellWindow w = cellsNear(grid, Box2(box.min() - margin, box.max() + margin));
            double best = kInf;
            for (int row = w.row0; !w.empty() && row <= w.row1; ++row)
                for (int col = w.col0; col <= w.col1; ++col)
                {
                    if (!grid.isOccupied(row, col))
                        continue;
                    const Box2 cell = cellBox(grid, row, col);
                    const double lowerBound = cell.exteriorDistance(box);
                    if (lowerBound > 0.0 && lowerBound >= std::min(best, reach))
                        continue;  // cannot beat the best found
                    best = std::min(best, convexSignedDistance(vertices, boxCorners(cell)));
                    if (best <= stopBelow)
                        return best;
                }
            return best;
        }

        double obstacleSignedDistance(const Pose2 &pose) const
        {
            if (objects.empty())
                return kInf;
            fcl::CollisionObjectd query(exactShape.geometry(), exactShape.transformAt(pose));
            DistanceData distance;
            manager.distance(&query, &distance, distanceCallback);
            if (distance.minDistance > 0.0)
                return distance.minDistance;
            CollideData contacts;
            contacts.request.enable_contact = true;
            contacts.request.num_max_contacts = objects.size();
            contacts.stopAtFirst = false;
            manager.collide(&query, &contacts, collideCallback);
            double depth = 0.0;
            for (std::size_t i = 0; i < contacts.result.numContacts(); ++i)
                depth = std::max(depth, contacts.result.getContact(i).penetration_depth);
            return -depth;
        }

        const World &world;
        Footprint footprint;
        CollisionParams params;
        double height;
        FootprintShape exactShape;
        FootprintShape inflatedShape;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
        fcl::DynamicAABBTreeCollisionManagerd manager;
    };

    CollisionChecker::CollisionChecker(const World &world, const Footprint &footprint, const CollisionParams &params)
        : impl_(std::make_unique<Impl>(world, footprint, params))
    {
    }

    CollisionChecker::~CollisionChecker() = default;

    bool CollisionChecker::inCollision(const Pose2 &pose) const
    {
        if (!pose.isFinite())
            return true;
        const Points vertices = impl_->footprint.verticesAt(pose);
        const double tolerance = impl_->params.contactTolerance;
        if (impl_->wallSlack(vertices) <= tolerance)
            return true;
        if (impl_->gridSignedDistance(vertices, tolerance, tolerance) <= tolerance)
            return true;
        return impl_->obstaclesHit(pose);
    }

    bool CollisionChecker::motionValid(const Pose2 &from, const Pose2 &to, double resolution) const
    {
        if (!(resolution > 0.0) || !std::isfinite(resolution))
            throw std::invalid_argument("CollisionChecker::motionValid: resolution must be positive and finite");
        if (inCollision(from) || inCollision(to))
            return false;
        // A footprint point moves at most |translation| + R |rotation| (R: circumscribed radius).
        const double sweep = (to.position() - from.position()).norm() +
                             impl_->footprint.circumscribedRadius() * std::abs(angleDifference(to.yaw, from.yaw));
        const double steps = std::ceil(sweep / resolution);
        if (steps > impl_->params.maxMotionSamples)
            throw std::invalid_argument("CollisionChecker::motionValid: resolution too fine for this motion");
        const int n = static_cast<int>(steps);
        for (int i = 1; i < n; ++i)
            if (inCollision(from.interpolate(to, static_cast<double>(i) / n)))
                return false;
        return true;
    }

    double CollisionChecker::signedDistance(const Pose2 &pose) const
    {
        if (!pose.isFinite())
            return -kInf;
        const Points vertices = impl_->footprint.verticesAt(pose);
        const double walls = impl_->wallSlack(vertices);
        const double obstacles = impl_->obstacleSignedDistance(pose);
        // Cells farther than the nearest wall or obstacle cannot be nearer; the bounds cap the search.
        const double reach = std::min({walls, obstacles, impl_->world.bounds().diagonal().norm()});
        const double grid = impl_->gridSignedDistance(vertices, reach, -kInf);
        // Free: the smallest clearance; in collision: the deepest penetration. Both are the minimum.
        return std::min({walls, obstacles, grid});
    }

    const Footprint &CollisionChecker::footprint() const
    {
        return impl_->footprint;
    }

    const World &CollisionChecker::world() const
    {
        return impl_->world;
    }

    const CollisionParams &CollisionChecker::params() const
    {
        return impl_->params;
    }
}  // namespace ompl_frtree
