// FRTree::Impl: scanning, and looking around with a limited field of view (turning in place to see more of a node's
// surroundings before anything there is declared dead, or to face where the robot is about to go).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "FRTreeImpl.h"
#include "ompl_frtree/decomposition/VisibleBoundary.h"
#include "ompl_frtree/geometry/Segment.h"

namespace ompl_frtree
{
    using frtree_detail::Clock;
    using frtree_detail::msSince;

    namespace
    {
        // Bearings seen from a node's place are kept in sectors this wide (360 of them).
        constexpr int kSectors = 360;
        constexpr double kSectorWidth = 2.0 * M_PI / kSectors;
        // Candidate view headings are this far apart (rad).
        constexpr double kHeadingStep = 5.0 * M_PI / 180.0;
        // A view must show at least this many sectors not seen yet to be worth the turn.
        constexpr int kMinNewSectors = 5;
        // Turns to look at one node in one go, at most (a 1-degree field of view needs no more to be useful).
        constexpr int kMaxLooks = 8;
        // The robot stands at its turning spot when this close to it (m).
        constexpr double kAtSpot = 0.01;
        // Points checked along each edge of the robot's own place for whether the sensor sees it.
        constexpr int kEdgeSamples = 8;
        // A point this close to an edge of the robot's own place is on it (the closing of visibleBoundaryPoints).
        constexpr double kOnEdge = 1e-6;
        // Places with room to turn that the search tries to reach over bridging regions, at most.
        constexpr std::size_t kBridgedSpots = 4;
        // A target closer than this to an edge of the field of view counts as outside it (rad).
        constexpr double kFaceInset = 10.0 * M_PI / 180.0;
        // The own place's edges are checked against the views before at points this far apart (m).
        constexpr double kPlaceCheckSpacing = 0.01;
        // Room beyond the footprint where nothing saw its surroundings: numerical, not free space (m).
        constexpr double kPlaceRoom = 1e-4;

        int sectorOf(double bearing)
        {
            const double t = std::fmod(bearing, 2.0 * M_PI);
            const int k = static_cast<int>(std::floor((t < 0.0 ? t + 2.0 * M_PI : t) / kSectorWidth));
            return std::clamp(k, 0, kSectors - 1);
        }

        double sectorBearing(int k)
        {
            return (k + 0.5) * kSectorWidth;
        }
    }  // namespace

    ConvexPolygon FRTree::Impl::ownPlace() const
    {
        return recentScans.empty() ? ownPlaceAt(pose) : recentScans.front().place;
    }

    ConvexPolygon FRTree::Impl::ownPlaceAt(const Pose2 &at) const
    {
        // Where the robot stands is free. At the start its surroundings within ownPlaceClearance count as free
        // too (the user's promise: nothing has looked there yet); later only where the views before saw them free
        // (checked along the outer edge and halfway out): an obstacle passed close by, or one in a corner the
        // sensor never faced, may stand a hair from the footprint.
        const ConvexPolygon footprint = robot.footprint.polygonAt(at);
        const ConvexPolygon wide = footprint.inflated(std::max(ownPlaceClearance, kPlaceRoom));
        if (!seenArea || seenArea->size() == 0)
            return wide;
        for (const ConvexPolygon &ring : {wide, footprint.inflated(0.5 * ownPlaceClearance)})
        {
            const std::vector<Eigen::Vector2d> &v = ring.vertices();
            for (std::size_t i = 0; i < v.size(); ++i)
            {
                const Eigen::Vector2d &a = v[i], &b = v[(i + 1) % v.size()];
                const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kPlaceCheckSpacing)));
                for (int k = 0; k < n; ++k)
                    if (!seenArea->contains(a + (b - a) * (static_cast<double>(k) / n)))
                        return footprint.inflated(kPlaceRoom);
            }
        }
        return wide;
    }

    ConvexPolygon FRTree::Impl::ownPlaceRegion(const LineSegmentDecomposition &decomposition,
                                               const std::vector<Eigen::Vector2d> &points) const
    {
        // The edges of the robot's own place that the sensor does not see all along separate it from everything
        // unseen beside and behind it: they bound the region, and the points beyond them need no other half-plane
        // (the decomposition's round ellipse would cut the footprint's corners for them). The region reaches out
        // along the sensor's view as far as places to turn in are searched, so that it can lead to one.
        const ConvexPolygon own = ownPlace();
        const std::vector<Eigen::Vector2d> &v = own.vertices();
        const double margin = sequenceParams.decomposition.margin;
        std::vector<HalfPlane> rows;
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            const Eigen::Vector2d &a = v[i], &b = v[(i + 1) % v.size()];
            bool seen = true;
            for (int k = 0; k <= kEdgeSamples && seen; ++k)
                seen = inView(bearingFromSensor(a + (b - a) * (static_cast<double>(k) / kEdgeSamples)), 0.0);
            if (seen)
                continue;
            const Eigen::Vector2d e = (b - a).normalized();
            rows.push_back(HalfPlane::through(a, Eigen::Vector2d(e.y(), -e.x())));
        }
        std::vector<Eigen::Vector2d> rest;
        for (const Eigen::Vector2d &p : points)
            if (std::all_of(rows.begin(), rows.end(), [&p](const HalfPlane &h) { return h.slack(p) > kOnEdge; }))
                rest.push_back(p);
        // The seed segment stops where the footprint would no longer fit about it (an obstacle seen within
        // lookReach): a segment ending at seen points grows a thin region that does not hold the robot.
        const double back = 0.5 * robot.footprint.circumscribedRadius();
        const Eigen::Vector2d from = pose.position() - back * unitVector(pose.yaw);
        const Eigen::Vector2d ahead = unitVector(sensorCentre());
        const double clearance = 0.5 * robot.footprint.minimumWidth() + margin;
        double reach = back + lookReach;
        auto blocked = [&](double r)
        {
            return std::any_of(rest.begin(), rest.end(),
                               [&](const Eigen::Vector2d &p)
                               { return pointSegmentDistance(p, from, pose.position() + r * ahead) <= clearance; });
        };
        while (reach > back && blocked(reach))
            reach = std::max(back, reach - lookStep);
        const ConvexPolygon region = decomposition.decompose(from, pose.position() + reach * ahead, rest);
        // The own place is free by assumption, not seen: its edges need no margin against sensor noise.
        return region.intersection(ConvexPolygon::fromHalfPlanes(rows, region.boundingBox()));
    }

    Scan FRTree::Impl::scanAt(Sensor &sensor, const Pose2 &at)
    {
        ConvexPolygon place = ownPlaceAt(at);  // before this scan joins the views
        recentScans.push_front({limitRange(sensor.scan(at)), std::move(place)});
        if (seenArea && !coversFullCircle(recentScans.front().scan))
            seenArea->add(recentScans.front().scan, recentScans.front().place);
        if (recentScans.size() > std::max<std::size_t>(unitedScans, 1))
            recentScans.pop_back();
        return recentScans.front().scan;
    }

    std::vector<Eigen::Vector2d> FRTree::Impl::visibleBoundary()
    {
        // What the robot stands on is free even where the sensor does not look: the unseen side is closed along
        // the robot's own place, never assumed free beyond it. The scans before saw where the robot came from:
        // the boundary of what they saw together, without the points of one boundary well inside what another
        // saw free (they bound nothing).
        fullView = coversFullCircle(scan);
        if (fullView)
            return visibleBoundaryPoints(scan, treeParams.boundarySpacing, ConvexPolygon(), treeParams.beamGapShare);
        const double margin = sequenceParams.decomposition.margin;
        std::vector<Eigen::Vector2d> points;
        for (std::size_t i = 0; i < recentScans.size(); ++i)
        {
            const SeenPlace &own = recentScans[i];
            // Closed a margin beyond the own place, so that regions (which keep the margin from every point) reach
            // its edges: the robot can move where it stands with the optimizer's margin.
            for (const Eigen::Vector2d &p : visibleBoundaryPoints(own.scan, treeParams.boundarySpacing,
                                                                  own.place.inflated(margin), treeParams.beamGapShare))
            {
                bool inner = false;
                for (std::size_t j = 0; j < recentScans.size() && !inner; ++j)
                    inner = j != i &&
                            (recentScans[j].place.slack(p) > margin || seesFreeDisc(recentScans[j].scan, p, margin));
                if (!inner)
                    points.push_back(p);
            }
        }
        return points;
    }

    double FRTree::Impl::sensorCentre() const
    {
        return scan.size() == 0 ? scan.pose.yaw : scan.pose.yaw + 0.5 * (scan.angles.front() + scan.angles.back());
    }

    double FRTree::Impl::bearingFromSensor(const Eigen::Vector2d &p) const
    {
        const Eigen::Vector2d d = p - scan.pose.position();
        return std::atan2(d.y(), d.x());
    }

    bool FRTree::Impl::inView(double bearing, double inset) const
    {
        if (fullView)
            return true;
        if (scan.size() == 0)
            return false;
        const double a = wrapAngle(bearing - scan.pose.yaw);
        return a >= scan.angles.front() + inset && a <= scan.angles.back() - inset;
    }

    void FRTree::Impl::markSeen(NodeId node)
    {
        looks.resize(tree->size());
        std::vector<bool> &seen = looks[node].seen;
        seen.resize(kSectors, false);
        for (int k = 0; k < kSectors; ++k)
            if (inView(sectorBearing(k), 0.0))
                seen[static_cast<std::size_t>(k)] = true;
    }

    bool FRTree::Impl::atNodePlace(NodeId node) const
    {
        // Views of a node are taken where it was expanded (its anchor holds the robot) or at its turning spot: the
        // regions of their children then connect to the node's anchor.
        const NodeLook &look = looks[node];
        if (look.spot && (pose.position() - *look.spot).norm() <= kAtSpot)
            return true;
        return node < anchors.size() && holdsRobot(anchors[node]);
    }

    std::optional<double> FRTree::Impl::nextLookHeading(NodeId node, std::optional<double> bearing) const
    {
        // Toward the bearing if one is asked for; otherwise the view that shows the most sectors not seen from the
        // node yet, with the least turning.
        if (bearing)
            return bearing;
        const std::vector<bool> &seen = looks[node].seen;
        const double halfFov = 0.5 * (scan.angles.back() - scan.angles.front());
        const double centre = sensorCentre();
        std::optional<double> best;
        int bestNew = kMinNewSectors - 1;
        const int steps = static_cast<int>(std::round(M_PI / kHeadingStep));
        for (int i = 0; i <= 2 * steps; ++i)
        {
            // 0, +1, -1, +2, -2, ... steps: the least turning first, so ties go to the smaller turn.
            const int j = (i + 1) / 2 * (i % 2 == 1 ? 1 : -1);
            const double heading = centre + j * kHeadingStep;
            int fresh = 0;
            for (int k = 0; k < kSectors; ++k)
                if (!seen[static_cast<std::size_t>(k)] && std::abs(wrapAngle(sectorBearing(k) - heading)) <= halfFov)
                    ++fresh;
            if (fresh > bestNew)
            {
                bestNew = fresh;
                best = heading;
            }
        }
        return best;
    }

    bool FRTree::Impl::findSpot(NodeId node)
    {
        // The nearest place, first straight along the sensor's view, then to its sides and back (where the scans
        // before may have seen), where a region grown from what was seen holds the disc the footprint sweeps when
        // it turns, and which the robot can reach from the node's anchor: directly, or else (for the nearest few)
        // over bridging regions.
        NodeLook &look = looks[node];
        const double disc = robot.footprint.circumscribedRadius() + optimizerParams.margin + turnClearance;
        const LineSegmentDecomposition decomposition(sequenceParams.decomposition);
        const double forward = sensorCentre();
        const int steps = static_cast<int>(std::floor(lookReach / lookStep + 1e-9));
        std::vector<std::pair<Eigen::Vector2d, ConvexPolygon>> roomy;  // places with room to turn, nearest first
        for (int k = 0; k <= steps; ++k)
            for (double side : {0.0, M_PI / 4.0, -M_PI / 4.0, M_PI / 2.0, -M_PI / 2.0, 0.75 * M_PI, -0.75 * M_PI, M_PI})
            {
                if (k == 0 && side != 0.0)
                    break;
                const Eigen::Vector2d c = pose.position() + k * lookStep * unitVector(forward + side);
                if (k > 0 && !seenFree(pose.position(), c))
                    continue;  // a region grown from a place not seen could lie anywhere in the unseen
                ConvexPolygon region = decomposition.seed(c, boundary, disc + lookStep);
                if (region.slack(c) < disc)
                    continue;
                // Straight there with the heading kept (along a strip as wide as the robot), or any hand-over.
                const bool straight =
                    anchors[node].containsFootprint(robot.footprint, Pose2(c, pose.yaw), -optimizerParams.margin);
                if (straight || builder->handOverSlack(anchors[node], region, corridorView()) >= optimizerParams.margin)
                {
                    look.spot = c;
                    look.spotPath = {std::move(region)};
                    return true;
                }
                roomy.emplace_back(c, std::move(region));
            }
        for (std::size_t i = 0; i < roomy.size() && i < kBridgedSpots; ++i)
        {
            std::vector<CorridorRegion> walk{{anchors[node], node}, {roomy[i].second, node}};
            if (!builder->bridgeHandOvers(walk, corridorView()))
                continue;
            look.spot = roomy[i].first;
            look.spotPath.clear();
            for (std::size_t j = 1; j < walk.size(); ++j)
                look.spotPath.push_back(walk[j].region);
            return true;
        }
        look.noSpot = true;
        OMPL_DEBUG("FRTree: no place to turn in near (%.2f, %.2f) to look around at node %zu", pose.x, pose.y, node);
        return false;
    }

    bool FRTree::Impl::turnAndLook(Modules &m, Sensor &sensor, NodeId node, double sensorHeading,
                                   const Eigen::Vector2d &goal, ReplanRecord &rec, ConvexPolygon &robotArea)
    {
        // Drive to the node's turning spot if the robot is not there, turn so that the sensor looks along
        // sensorHeading, scan, and add what this view shows to the node.
        NodeLook &look = looks[node];
        if (!look.spot && (look.noSpot || !findSpot(node)))
            return false;
        brakeToRest(sensor);  // it turns to look from rest
        CorridorProblem problem;
        problem.start = pose;
        const bool away = (pose.position() - *look.spot).norm() > kAtSpot;
        if (away)
        {
            problem.corridor.push_back(anchors[node]);
            problem.corridor.insert(problem.corridor.end(), look.spotPath.begin(), look.spotPath.end());
        }
        else
            problem.corridor.push_back(look.spotPath.back());
        problem.target = *look.spot;
        problem.goal = Pose2(*look.spot, pose.yaw + wrapAngle(sensorHeading - sensorCentre()));
        // To the spot and round in one go; else (a unicycle cannot always do both in one trajectory) to the spot
        // with the heading kept, then round on the spot.
        std::vector<CorridorProblem> legs{problem};
        if (away)
        {
            CorridorProblem there = problem, round = problem;
            there.goal.reset();  // toward the spot: it ends where the optimizer can stop
            round.corridor = {look.spotPath.back()};
            legs.push_back(std::move(there));
            legs.push_back(std::move(round));
        }
        for (std::size_t leg = 0; leg < legs.size(); ++leg)
        {
            CorridorProblem &step = legs[leg];
            if (!planReady)
                startPlan(sensor);
            step.start = pose;
            // With acceleration limits the turn starts from the robot's command; without, from rest as before.
            if (robot.maxAcceleration > 0.0 || robot.maxYawAcceleration > 0.0)
                step.startVelocity = velocity;
            if (leg == 2)
                step.goal->x = pose.x, step.goal->y = pose.y;  // round where the first leg stopped
            auto t0 = Clock::now();
            OptimizationResult result = m.optimizer.solve(step);
            planReady = false;
            if (!result.success)
                result = m.patientOptimizer.solve(step);
            refuseUnsafe(result);
            stats.trajectoryOptimizationMs.back() += msSince(t0);
            if (!result.success && leg == 0 && legs.size() > 1)
                continue;  // try the two legs
            if (!result.success)
            {
                OMPL_DEBUG(
                    "FRTree: cannot turn to look at node %zu from (%.2f, %.2f) at (%.2f, %.2f) (leg %zu of %zu): %s",
                    node, pose.x, pose.y, look.spot->x(), look.spot->y(), leg + 1, legs.size(), result.message.c_str());
                look.noSpot = true;
                return false;
            }
            rec.corridor.insert(rec.corridor.end(), step.corridor.begin(), step.corridor.end());
            double scanMs = 0.0;
            const bool completed = execute(sensor, result.trajectory, scanMs, false);
            stats.scanMs.push_back(scanMs);
            velocity.setZero();  // it stops to look
            // The region that holds the robot best: a turn's fixed last pose needs no margin, and a robot area
            // that does not hold the robot would fail every drive from here (start footprint outside region 0).
            double best = -INFINITY;
            for (const ConvexPolygon &region : step.corridor)
            {
                const double slack = region.footprintSlack(robot.footprint, pose);
                if (slack >= 0.0 && slack > best)
                    best = slack, robotArea = region;
            }
            if (!completed)
            {
                look.noSpot = true;  // something newly seen is in the way
                return false;
            }
            if (leg == 0)
                break;  // there and round in one go
        }
        ++stats.looks;
        auto t0 = Clock::now();
        scan = scanAt(sensor, pose);
        stats.scanMs.push_back(msSince(t0));
        t0 = Clock::now();
        boundary = visibleBoundary();
        LookRecord seen{pose, scan.pose, {}};
        for (std::size_t i = 0; i < scan.size(); ++i)
            seen.scanPoints.push_back(scan.endpoint(i));
        rec.looks.push_back(std::move(seen));
        if (tree->node(node).status == NodeStatus::Visited)  // a dead end already settled gets no more children
        {
            viewApproach = look.spotPath;
            const ExpansionReport report =
                m.update.addView(*tree, node, scan, goal, ExpansionView{&boundary, false, {}, {}});
            viewApproach.clear();
            OMPL_DEBUG("FRTree: looked around at node %zu from (%.2f, %.2f, %.2f): %zu directions, kept %zu", node,
                       pose.x, pose.y, pose.yaw, report.directions.size(), report.prune.kept().size());
        }
        markSeen(node);
        looks[node].seen[static_cast<std::size_t>(sectorOf(sensorHeading))] = true;  // looked there, come what may
        stats.treeConstructionMs.back() += msSince(t0);
        return true;
    }

    void FRTree::Impl::lookAround(Modules &m, Sensor &sensor, NodeId node, const Eigen::Vector2d &goal,
                                  ReplanRecord &rec, ConvexPolygon &robotArea)
    {
        // With a limited field of view, before anything here is declared dead or the robot leaves: turn and look
        // toward the goal if it was not in view, and around while no direction is open.
        looks.resize(tree->size());
        looks[node].seen.resize(kSectors, false);
        OMPL_DEBUG("FRTree: look around at node %zu? full view %d, at its place %d, alive %d", node, fullView,
                   atNodePlace(node), DynamicTreeUpdate::isAlive(*tree, node));
        for (int k = 0; k < kMaxLooks && !fullView && atNodePlace(node); ++k)
        {
            const double goalBearing = bearingFromSensor(goal);
            std::optional<double> bearing;
            if (!looks[node].seen[static_cast<std::size_t>(sectorOf(goalBearing))])
                bearing = goalBearing;
            else if (DynamicTreeUpdate::isAlive(*tree, node) && !looks[node].revisited)
                break;  // come back to look (returnToLook): its visited children led nowhere
            const std::optional<double> heading = nextLookHeading(node, bearing);
            if (!heading || !turnAndLook(m, sensor, node, *heading, goal, rec, robotArea))
                break;
        }
        if (looks[node].pending)
        {
            // Nothing more will be seen from here now: a node with nothing open is dead for what was seen.
            looks[node].pending = false;
            m.update.settle(*tree, node, boundary);
        }
    }

    bool FRTree::Impl::returnToLook(Modules &m, Sensor &sensor, NodeId &current, ReplanRecord &rec,
                                    ConvexPolygon &robotArea)
    {
        // The tree is exhausted, but a node left while it still had open children may hide a way on in the
        // bearings its views never showed: drive back to the nearest such node (each once; the next nearest if
        // the drive fails) and look around there.
        if (fullView)
            return false;
        looks.resize(tree->size());
        std::vector<std::pair<double, NodeId>> unlooked;
        for (NodeId n = 0; n < looks.size() && n < anchors.size(); ++n)
        {
            const NodeLook &look = looks[n];
            const TreeNode &node = tree->node(n);
            const long unseen = std::count(look.seen.begin(), look.seen.end(), false);
            if (node.expanded && node.status != NodeStatus::Dead && !look.revisited && !look.noSpot &&
                unseen >= kMinNewSectors && !anchors[n].isEmpty())
                unlooked.emplace_back((node.replanPoint - pose.position()).norm(), n);
        }
        std::sort(unlooked.begin(), unlooked.end());
        for (const auto &[distance, best] : unlooked)
        {
            looks[best].revisited = true;
            OMPL_DEBUG("FRTree: the tree is exhausted; back to node %zu (%.2f m away) to look around there", best,
                       distance);
            if (atNodePlace(best) || driveBackTo(m, sensor, current, best, rec, robotArea))
            {
                current = best;
                return true;
            }
        }
        return false;
    }

    bool FRTree::Impl::driveBackTo(Modules &m, Sensor &sensor, NodeId current, NodeId node, ReplanRecord &rec,
                                   ConvexPolygon &robotArea)
    {
        // Through the graph of known regions (the global choice), else along the tree; the walk ends in the
        // node's anchor, which holds its place.
        std::vector<std::vector<CorridorRegion>> corridors;
        searchFromRobot(robotArea, current);
        if (goalSelection != GoalSelectionMode::Paper)
            corridors.push_back(graphCorridor(node));
        corridors.push_back(
            builder->buildCorridor(*tree, tree->path(current, node), anchors, passages, robotArea, pose));
        const std::size_t plansBefore = plans.size();
        NodeId lastNode = FreeRegionTree::NO_NODE;
        for (std::size_t k = 0; k < corridors.size() && plans.size() == plansBefore; ++k)
        {
            if (corridors[k].empty())
                continue;
            corridors[k].push_back({anchors[node], node});
            if (drive(m, sensor, std::move(corridors[k]), tree->node(node).replanPoint, rec, robotArea, lastNode) ==
                DriveOutcome::Arrived)
                return true;
        }
        return false;
    }

    bool FRTree::Impl::faceTarget(Modules &m, Sensor &sensor, NodeId node, const Eigen::Vector2d &target,
                                  const Eigen::Vector2d &goal, ReplanRecord &rec, ConvexPolygon &robotArea)
    {
        // Before driving toward a target outside the field of view, turn to see the way (and add that view).
        OMPL_DEBUG("FRTree: face target (%.2f, %.2f) from node %zu? full view %d, at its place %d, in view %d",
                   target.x(), target.y(), node, fullView, atNodePlace(node), inView(bearingFromSensor(target), 0.0));
        if (fullView || !atNodePlace(node))
            return false;
        const double bearing = bearingFromSensor(target);
        const double inset = std::min(kFaceInset, 0.25 * (scan.angles.back() - scan.angles.front()));
        if (inView(bearing, inset))
            return false;
        return turnAndLook(m, sensor, node, bearing, goal, rec, robotArea);
    }
}  // namespace ompl_frtree
