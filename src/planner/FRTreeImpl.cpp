#include "FRTreeImpl.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <optional>

#include "ompl_frtree/adapter/StatePose.h"

namespace ob = ompl::base;

namespace ompl_frtree
{
    using frtree_detail::Clock;
    using frtree_detail::CorridorRegion;
    using frtree_detail::msSince;

    namespace
    {
        // Turns to face a chosen target outside the field of view, at most, per replanning cycle.
        constexpr int kMaxFacings = 2;
        // Evenly spread headings at which a footprint placement is searched in a hand-over.
        constexpr int kPlacementYaws = 36;
    }  // namespace

    // ------------------------------------------------------------------------------------- the replanning loop

    Scan FRTree::Impl::limitRange(Scan scan) const
    {
        // Perception sees no further than sensor_range, whatever the device reports.
        if (scan.maxRange > sensorRange)
        {
            scan.maxRange = sensorRange;
            for (double &r : scan.ranges)
                if (r > sensorRange)
                    r = std::numeric_limits<double>::infinity();
        }
        return scan;
    }

    ConvexPolygon FRTree::Impl::robotRegion(const std::vector<Eigen::Vector2d> &points,
                                            const ConvexPolygon &fallback) const
    {
        // A free region around the robot from this scan: with a limited field of view, bounded by the robot's own
        // place where the sensor does not see it and reaching out along the view (regions grown from the points
        // alone hug the own place and leave the robot no room to hand over); else grown along its long axis, or
        // from a disc about it. If the footprint fits in none (tight spot), the region the last trajectory ended
        // in, which held the footprint and stays free.
        const Footprint &fp = robot.footprint;
        const Eigen::Vector2d axis = 0.5 * fp.circumscribedRadius() * unitVector(pose.yaw);
        const LineSegmentDecomposition decomposition(sequenceParams.decomposition);
        const std::function<ConvexPolygon()> candidates[] = {
            [&] { return fullView ? ConvexPolygon() : ownPlaceRegion(decomposition, points); },
            [&] { return decomposition.decompose(pose.position() - axis, pose.position() + axis, points); },
            [&] { return decomposition.seed(pose.position(), points, 2.0 * fp.circumscribedRadius()); }};
        for (const auto &candidate : candidates)
        {
            ConvexPolygon region = candidate();
            if (region.containsFootprint(fp, pose, -optimizerParams.margin))
                return region;
        }
        return fallback;
    }

    std::vector<CorridorRegion> FRTree::Impl::buildCorridor(const TreePath &path, const ConvexPolygon &start) const
    {
        // Through the tree: up a node's Q_B, Q_A, then the region its parent was expanded from; down the region
        // the parent was expanded from, then the child's Q_A, Q_B. Consecutive regions of this walk overlap by
        // construction (each child's regions grow from where the robot stood when it expanded the parent).
        std::vector<CorridorRegion> corridor{{start, FreeRegionTree::NO_NODE}};
        auto push = [&corridor](const ConvexPolygon &region, NodeId node)
        {
            if (!region.isEmpty())
                corridor.push_back({region, node});
        };
        const auto &nodes = path.nodes;
        for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
        {
            const TreeNode &a = tree->node(nodes[i]);
            const TreeNode &b = tree->node(nodes[i + 1]);
            if (b.id == a.parent)
            {
                for (auto q = passages[a.id].rbegin(); q != passages[a.id].rend(); ++q)
                    push(*q, a.id);
                push(anchors[b.id], b.id);
            }
            else
            {
                push(anchors[a.id], a.id);
                for (const ConvexPolygon &q : passages[b.id])
                    push(q, b.id);
            }
        }
        startFromRobot(corridor);
        return corridor;
    }

    void FRTree::Impl::startFromRobot(std::vector<CorridorRegion> &corridor) const
    {
        // Start from the last region that already holds the robot: no detour through regions behind it.
        std::size_t first = 0;
        for (std::size_t j = corridor.size(); j-- > 1;)
            if (corridor[j].region.containsFootprint(robot.footprint, pose, -optimizerParams.margin))
            {
                first = j;
                break;
            }
        corridor.erase(corridor.begin(), corridor.begin() + static_cast<std::ptrdiff_t>(first));
    }

    std::vector<CorridorRegion> FRTree::Impl::graphCorridor(NodeId target) const
    {
        // The shortest route of known free regions from the robot to the node's Q_B, across branches.
        std::vector<CorridorRegion> corridor;
        if (target >= passageEnd.size() || passageEnd[target] == RegionGraph::NO_REGION)
            return corridor;
        for (RegionId id : graph->routeTo(passageEnd[target]).regions)
            corridor.push_back({graph->region(id), graph->owner(id)});
        startFromRobot(corridor);
        return corridor;
    }

    void FRTree::Impl::startGlobalChoice(const Box2 &bounds)
    {
        graph = std::make_unique<RegionGraph>(robot.footprint, optimizerParams.margin);
        // Inflate seen points by half the robot's width less 0.75 cells: every gap it can pass stays open.
        CostToGoParams params;
        params.resolution = costToGoResolution;
        params.inflation = std::max(0.0, 0.5 * robot.footprint.minimumWidth() - 0.75 * costToGoResolution);
        field = std::make_unique<CostToGoField>(bounds, params);
        passageEnd.clear();
        lastRobotArea = RegionGraph::NO_REGION;
    }

    void FRTree::Impl::updateGlobalChoice(const ConvexPolygon &robotArea, NodeId current, const Eigen::Vector2d &goal)
    {
        // This cycle's obstacles and free region around the robot, and the passages of nodes new to the choice.
        field->addObstaclePoints(scan.hitPoints());
        field->update(goal);
        // The robot area is the last cycle's region again when this scan gave none that holds the footprint.
        if (lastRobotArea == RegionGraph::NO_REGION || graph->region(lastRobotArea).vertices() != robotArea.vertices())
            lastRobotArea = graph->add(robotArea, current);
        passageEnd.resize(tree->size(), RegionGraph::NO_REGION);
        passages.resize(tree->size());
        for (const TreeNode &n : tree->nodes())
        {
            if (n.status != NodeStatus::Open || passageEnd[n.id] != RegionGraph::NO_REGION)
                continue;
            for (const ConvexPolygon &q : passages[n.id])
                passageEnd[n.id] = graph->add(q, n.id);
        }
        graph->search(pose, -optimizerParams.margin);
    }

    GoalSelectionResult FRTree::Impl::selectGoal(const Modules &m, NodeId current, const Eigen::Vector2d &goal)
    {
        if (goalSelection == GoalSelectionMode::Paper)
            return m.selection.select(*tree, current, goal);
        GlobalGoalCosts costs;  // the drive from the robot through the graph, the cost-to-go around seen obstacles
        costs.driveLength = [this](NodeId id)
        {
            return id < passageEnd.size() && passageEnd[id] != RegionGraph::NO_REGION
                       ? graph->distanceTo(passageEnd[id], tree->node(id).replanPoint)
                       : std::numeric_limits<double>::infinity();
        };
        costs.costToGo = [this](const Eigen::Vector2d &p) { return field->costToGo(p); };
        costs.branchSwitchCost = branchSwitchCost;
        costs.costToGoWeight = costToGoWeight;
        if (goalSelection == GoalSelectionMode::Hybrid)
            return m.selection.select(*tree, current, goal, &costs);
        return m.selection.selectGlobal(*tree, current, goal, costs);
    }

    bool FRTree::Impl::execute(Sensor &sensor, const Trajectory &trajectory, double &scanMs)
    {
        // Drive the trajectory densely; every recheckDistance, rescan and stop before any pose of the rest of the
        // motion whose footprint would contain a newly seen point (the corridor was wrong there).
        const std::vector<Pose2> dense = trajectory.densify(optimizerParams.denseStep, optimizerParams.denseYawStep);
        double sinceScan = 0.0;
        for (std::size_t i = 1; i < dense.size(); ++i)
        {
            sinceScan += (dense[i].position() - dense[i - 1].position()).norm();
            if (sinceScan >= recheckDistance)
            {
                sinceScan = 0.0;
                const auto t0 = Clock::now();
                const Scan scan = scanAt(sensor, dense[i - 1]);
                scanMs += msSince(t0);
                const auto hits = scan.hitPoints();
                const double reach = robot.footprint.circumscribedRadius() + optimizerParams.margin;
                for (std::size_t k = i; k < dense.size(); ++k)
                {
                    std::optional<ConvexPolygon> body;  // built only when a hit is near this pose
                    for (const auto &h : hits)
                    {
                        if ((h - dense[k].position()).squaredNorm() > reach * reach)
                            continue;
                        if (!body)
                            body = robot.footprint.polygonAt(dense[k]);
                        if (body->slack(h) > -optimizerParams.margin)
                            return false;
                    }
                }
            }
            path.push_back(dense[i]);
            pose = dense[i];
        }
        return true;
    }

    bool FRTree::Impl::drive(Modules &m, Sensor &sensor, std::vector<CorridorRegion> corridor,
                             const Eigen::Vector2d &target, ReplanRecord &rec, ConvexPolygon &robotRegionOut,
                             NodeId &lastNode)
    {
        // Long corridors (backtracking) are driven in windows of a few regions, each aiming at the hand-over to
        // the next window; the robot ends each window inside its last region, where the next window starts.
        if (!bridgeHandOvers(corridor))
        {
            OMPL_DEBUG("FRTree: the footprint does not fit in a hand-over of the corridor");
            return false;
        }
        std::size_t first = 0;
        while (true)
        {
            // The whole window first; if Ipopt fails there, only into the next region, aiming at the hand-over
            // after it, then just into the hand-over itself (short problems are solved far more reliably).
            const std::size_t full = std::min(corridor.size() - 1, first + maxWindowRegions - 1);
            auto windowTarget = [&](std::size_t end)
            { return end + 1 == corridor.size() ? target : handOverPlacement(corridor[end], corridor[end + 1]); };
            const std::size_t next = std::min(full, first + 1);
            const std::vector<std::pair<std::size_t, Eigen::Vector2d>> attempts{
                {full, windowTarget(full)},
                {next, windowTarget(next)},
                {next, next > first ? handOverPlacement(corridor[first], corridor[next]) : target}};
            const auto t0 = Clock::now();
            std::size_t last = full;
            CorridorProblem problem;
            OptimizationResult result;
            for (std::size_t k = 0; k < attempts.size() && !result.success && result.message != "stopped"; ++k)
            {
                if (k > 0 && attempts[k].first == attempts[k - 1].first && attempts[k].second == attempts[k - 1].second)
                    continue;
                last = attempts[k].first;
                problem = windowProblem(corridor, first, last, attempts[k].second);
                result = m.optimizer.solve(problem);
            }
            if (!result.success && result.message != "stopped")
                result = m.patientOptimizer.solve(problem);
            stats.trajectoryOptimizationMs.back() += msSince(t0);
            const bool final = last + 1 == corridor.size();
            if (!result.success)
            {
                OMPL_DEBUG("FRTree: trajectory optimization failed (%zu regions): %s", problem.corridor.size(),
                           result.message.c_str());
                return false;
            }
            rec.corridor.insert(rec.corridor.end(), problem.corridor.begin(), problem.corridor.end());
            double scanMs = 0.0;
            const bool completed = execute(sensor, result.trajectory, scanMs);
            stats.scanMs.push_back(scanMs);
            if (!result.trajectory.controls.empty())
                velocity = completed ? result.trajectory.controls.back() : Eigen::Vector3d::Zero();
            robotRegionOut = corridor[last].region;
            lastNode = corridor[last].node;
            if (!completed)
                return false;
            if (final)
                return true;
            first = last;
        }
    }

    Eigen::Vector2d FRTree::Impl::handOverPlacement(const CorridorRegion &a, const CorridorRegion &b) const
    {
        const ConvexPolygon meet = a.region.intersection(b.region);
        const FootprintPlacement placement = bestPlacement(meet);
        return std::isfinite(placement.slack) ? placement.pose.position() : meet.centroid();
    }

    CorridorProblem FRTree::Impl::windowProblem(const std::vector<CorridorRegion> &corridor, std::size_t first,
                                                std::size_t last, const Eigen::Vector2d &target) const
    {
        CorridorProblem problem;
        problem.start = pose;
        problem.startVelocity = velocity;
        for (std::size_t j = first; j <= last; ++j)
            problem.corridor.push_back(corridor[j].region);
        problem.target = target;
        return problem;
    }

    namespace
    {
        // p is nearer the sensor than the beams on either side of its bearing, by margin, within the fov.
        bool seenByBeams(const Scan &scan, bool full, const Eigen::Vector2d &p, double margin)
        {
            const Eigen::Vector2d d = p - scan.pose.position();
            const double angle = wrapAngle(std::atan2(d.y(), d.x()) - scan.pose.yaw);
            if (!full && (angle < scan.angles.front() || angle > scan.angles.back()))
                return false;  // outside the field of view: not seen
            const auto it = std::lower_bound(scan.angles.begin(), scan.angles.end(), angle);
            const std::size_t hi = it == scan.angles.end() ? 0 : static_cast<std::size_t>(it - scan.angles.begin());
            const std::size_t lo = hi == 0 ? scan.size() - 1 : hi - 1;
            const double reach = std::min(scan.hit(lo) ? scan.ranges[lo] : scan.maxRange,
                                          scan.hit(hi) ? scan.ranges[hi] : scan.maxRange);
            return d.norm() < reach - margin;
        }
    }  // namespace

    bool FRTree::Impl::seenFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
    {
        // Every point of the segment, every 5 cm, is nearer the sensor than the beams on either side of it (with a
        // limited field of view, of one of the recent scans, or inside the robot's own place then).
        if (scan.size() == 0)
            return false;
        const double margin = sequenceParams.decomposition.margin;
        auto seen = [&](const Eigen::Vector2d &p)
        {
            if (fullView)
                return seenByBeams(scan, true, p, margin);
            return std::any_of(
                recentScans.begin(), recentScans.end(),
                [&](const SeenPlace &s)
                { return s.place.slack(p) > margin || (s.scan.size() > 0 && seenByBeams(s.scan, false, p, margin)); });
        };
        const int samples = 1 + static_cast<int>(std::ceil((b - a).norm() / 0.05));
        for (int k = 0; k <= samples; ++k)
            if (!seen(a + (b - a) * (static_cast<double>(k) / samples)))
                return false;
        return true;
    }

    double FRTree::Impl::handOverSlack(const ConvexPolygon &a, const ConvexPolygon &b) const
    {
        return bestPlacement(a.intersection(b)).slack;
    }

    FootprintPlacement FRTree::Impl::bestPlacement(const ConvexPolygon &meet) const
    {
        if (fullView)
            return meet.bestFootprintPlacement(robot.footprint);
        // A limited field of view leaves the robot strips as wide as itself (its own place, where unseen): try its
        // heading, and along the edges.
        std::vector<double> yaws{pose.yaw};
        const std::vector<Eigen::Vector2d> &v = meet.vertices();
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            const Eigen::Vector2d e = v[(i + 1) % v.size()] - v[i];
            yaws.push_back(std::atan2(e.y(), e.x()));
            yaws.push_back(yaws.back() + M_PI);
        }
        return meet.bestFootprintPlacement(robot.footprint, kPlacementYaws, yaws);
    }

    std::optional<ConvexPolygon> FRTree::Impl::bridge(const ConvexPolygon &a, const ConvexPolygon &b) const
    {
        // Regions grown from this scan along segments through the meeting place of a and b, in several
        // orientations (a narrow gap is only passable along its axis); the one whose hand-overs with both leave
        // the footprint the most slack.
        const ConvexPolygon meet = a.intersection(b);
        const Eigen::Vector2d middle = 0.5 * (a.centroid() + b.centroid());
        const std::vector<Eigen::Vector2d> centres{meet.isEmpty() ? middle : meet.centroid(), middle};
        const double reach = robot.footprint.circumscribedRadius();
        DecompositionParams strip = sequenceParams.decomposition;
        strip.maxShortAxis = bridgeShortAxis;
        LineSegmentDecomposition decomposition(strip);
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments{{a.centroid(), b.centroid()}};
        for (const Eigen::Vector2d &centre : centres)
            for (double half : {reach + 0.2, 2.0 * reach + 0.2})
                for (int k = 0; k < bridgeOrientations; ++k)
                {
                    const Eigen::Vector2d u = half * unitVector(M_PI * k / bridgeOrientations);
                    segments.emplace_back(centre - u, centre + u);
                }
        std::optional<ConvexPolygon> best;
        double bestSlack = optimizerParams.margin;
        for (const auto &[p, q] : segments)
        {
            if (!seenFree(p, q))
                continue;  // a region is only grown where this scan saw free space
            ConvexPolygon candidate = decomposition.decompose(p, q, boundary);
            const double slack = std::min(handOverSlack(a, candidate), handOverSlack(candidate, b));
            if (slack >= bestSlack)
            {
                bestSlack = slack;
                best = std::move(candidate);
            }
        }
        return best;
    }

    bool FRTree::Impl::bridgeHandOvers(std::vector<CorridorRegion> &corridor) const
    {
        // A hand-over knot holds the whole footprint in the intersection of two regions: where no heading fits,
        // a bridging region is inserted, or the corridor is impassable (and Ipopt need not be asked).
        for (std::size_t j = 0; j + 1 < corridor.size(); ++j)
        {
            if (handOverSlack(corridor[j].region, corridor[j + 1].region) >= optimizerParams.margin)
                continue;
            std::optional<ConvexPolygon> region = bridge(corridor[j].region, corridor[j + 1].region);
            if (!region && j + 2 < corridor.size())
            {
                // The next region itself may be too thin (a lens through a gap): bridge over it.
                region = bridge(corridor[j].region, corridor[j + 2].region);
                if (region)
                    corridor.erase(corridor.begin() + static_cast<std::ptrdiff_t>(j + 1));
            }
            if (!region)
            {
                OMPL_DEBUG("FRTree: hand-over %zu of %zu (nodes %d -> %d) holds no footprint (slack %.3f), no bridge",
                           j, corridor.size(), static_cast<int>(corridor[j].node),
                           static_cast<int>(corridor[j + 1].node),
                           handOverSlack(corridor[j].region, corridor[j + 1].region));
                return false;
            }
            corridor.insert(corridor.begin() + static_cast<std::ptrdiff_t>(j + 1), {*region, corridor[j].node});
            ++j;
        }
        return true;
    }

    bool FRTree::Impl::buildPassage(NodeId child)
    {
        // The anchor of the parent, Q_A and Q_B, with a bridge wherever a hand-over cannot hold the footprint.
        const TreeNode &c = tree->node(child);
        passages.resize(tree->size());
        // A child of a later view (limited field of view) starts where the robot turned to look.
        std::vector<CorridorRegion> walk{{anchors[c.parent], c.parent}};
        for (const ConvexPolygon &q : viewApproach)
            walk.push_back({q, child});
        walk.push_back({c.sequence.regions[0], child});
        walk.push_back({c.sequence.regions[1], child});
        if (!bridgeHandOvers(walk))
            return false;
        passages[child].clear();
        for (std::size_t j = 1; j < walk.size(); ++j)
            passages[child].push_back(walk[j].region);
        return true;
    }

    OptimizerParams FRTree::Impl::patientParams() const
    {
        // Twice the knots and half the nominal speed: room to turn the body where a hand-over is tight.
        OptimizerParams p = optimizerParams;
        p.knotSpacing *= 0.5;
        p.knotYawSpacing *= 0.5;
        p.maxSteps = std::max(p.maxSteps, 2 * p.maxSteps);
        p.nominalSpeedRatio *= 0.5;
        p.nominalYawRateRatio *= 0.5;
        p.maxIterations *= 2;
        return p;
    }

    void FRTree::Impl::record(ReplanRecord &r) const
    {
        r.treeSize = tree->size();
        r.nodeStatus.clear();
        for (const auto &n : tree->nodes())
            r.nodeStatus.push_back(static_cast<int>(n.status));
        r.pathEnd = path.size();
    }

    FRTree::Impl::Outcome FRTree::Impl::navigate(Sensor &sensor, const Pose2 &start, const Eigen::Vector2d &goal,
                                                 const Box2 &bounds, const ob::PlannerTerminationCondition &ptc,
                                                 std::atomic<int> &replans, std::atomic<int> &nodes)
    {
        // The global choice tests V and D where a node leads (TreeParams::historyAtFurthestRegion).
        TreeParams treeRules = treeParams;
        treeRules.historyAtFurthestRegion = goalSelection == GoalSelectionMode::Global;
        Modules m{DynamicTreeUpdate(robot.footprint, treeRules, featureParams, directionParams, sequenceParams),
                  IntermediateGoalSelection(treeRules),
                  CorridorOptimizer(robot.footprint, robot.model, robot.maxSpeed, robot.maxYawRate, optimizerParams),
                  CorridorOptimizer(robot.footprint, robot.model, robot.maxSpeed, robot.maxYawRate, patientParams())};
        m.update.setTraversabilityCheck([this](const FreeRegionTree &, NodeId child) { return buildPassage(child); });
        // The termination condition also ends an optimization under way (between Ipopt iterations), so solve()
        // returns soon after it fires, whatever the length of the corridor being driven.
        m.optimizer.setStopRequest([&ptc] { return ptc(); });
        m.patientOptimizer.setStopRequest([&ptc] { return ptc(); });
        tree = std::make_unique<FreeRegionTree>(start.position());
        if (goalSelection != GoalSelectionMode::Paper)
            startGlobalChoice(bounds);
        pose = start;
        path.assign(1, start);
        NodeId current = tree->root();
        ConvexPolygon robotArea;  // the region holding the robot (empty before the first scan)

        for (unsigned int cycle = 0; cycle < maxReplans; ++cycle)
        {
            if ((pose.position() - goal).norm() <= goalTolerance)
                return Outcome::Reached;
            if (ptc)
                return Outcome::Stopped;
            ReplanRecord rec;
            rec.pose = pose;
            auto t0 = Clock::now();
            scan = scanAt(sensor, pose);
            stats.scanMs.push_back(msSince(t0));
            rec.sensorPose = scan.pose;
            for (std::size_t i = 0; i < scan.size(); ++i)
                rec.scanPoints.push_back(scan.endpoint(i));

            // Algorithm 1 at the node the robot reached (a node reached again by backtracking is expanded already).
            t0 = Clock::now();
            boundary = visibleBoundary();
            robotArea = robotRegion(boundary, robotArea);
            if (!tree->node(current).expanded)
            {
                anchors.resize(tree->size());  // the tree only grows; nodes not expanded have no anchor yet
                anchors[current] = robotArea;
                // With a limited field of view the node is settled only after looking around (lookAround).
                const ExpansionReport report =
                    m.update.expand(*tree, current, scan, goal, ExpansionView{&boundary, fullView});
                markSeen(current);
                looks[current].pending = !fullView;
                std::string verdicts;
                for (const auto &v : report.prune.verdicts)
                    verdicts += std::string(" ") + toString(v.reason);
                OMPL_DEBUG("FRTree: node %zu at (%.2f, %.2f): %zu feature points, %zu directions, kept %zu:%s", current,
                           pose.x, pose.y, report.featurePoints.size(), report.directions.size(),
                           report.prune.kept().size(), verdicts.c_str());
            }
            stats.treeConstructionMs.push_back(msSince(t0));

            // Algorithm 2 (or the global choice), then Eq. (1) in the corridor to the chosen node; a node whose
            // corridor the robot cannot traverse is dead, and the choice is made again.
            t0 = Clock::now();
            if (goalSelection != GoalSelectionMode::Paper)
                updateGlobalChoice(robotArea, current, goal);
            stats.goalSelectionMs.push_back(msSince(t0));
            stats.trajectoryOptimizationMs.push_back(0.0);
            lookAround(m, sensor, current, goal, rec, robotArea);
            bool moved = false;
            int facings = 0;
            while (!moved && !ptc)
            {
                t0 = Clock::now();
                const GoalSelectionResult choice = selectGoal(m, current, goal);
                stats.goalSelectionMs.back() += msSince(t0);
                if (!choice.selected())
                {
                    const std::size_t reopened = m.update.reconsiderPruned(*tree).size();
                    OMPL_DEBUG("FRTree: the tree is exhausted; %zu pruned children reopened", reopened);
                    if (reopened > 0)
                        continue;
                    if (returnToLook(m, sensor, current, rec, robotArea))
                        break;  // back at a node with bearings not yet seen: the next cycle looks around there
                }
                if (!choice.selected())
                {
                    record(rec);
                    history.push_back(std::move(rec));
                    return Outcome::Exhausted;
                }
                driveFailures.resize(tree->size(), 0);
                const TreeNode &chosen = tree->node(choice.node);
                OMPL_DEBUG("FRTree: chose node %zu at (%.2f, %.2f) of %zu candidates: drive %.2f + to go %.2f = %.2f",
                           choice.node, chosen.replanPoint.x(), chosen.replanPoint.y(), choice.candidates.size(),
                           choice.candidates.front().pathLength, choice.candidates.front().costToGo, choice.cost);
                const bool goalInReach = std::any_of(chosen.sequence.regions.begin(), chosen.sequence.regions.end(),
                                                     [&goal](const ConvexPolygon &q) { return q.contains(goal); });
                const Eigen::Vector2d target = goalInReach ? goal : chosen.replanPoint;
                if (facings < kMaxFacings && faceTarget(m, sensor, current, target, goal, rec, robotArea))
                {
                    ++facings;
                    continue;  // turned to see the way there: select again with what that view showed
                }
                // The global choice drives through the shortest corridor of known regions, and along the tree
                // if that corridor cannot be driven; Algorithm 2 drives along the tree.
                std::vector<std::vector<CorridorRegion>> corridors;
                if (goalSelection != GoalSelectionMode::Paper)
                    corridors.push_back(graphCorridor(choice.node));
                corridors.push_back(buildCorridor(choice.path, robotArea));
                rec.chosenNode = static_cast<int>(choice.node);
                rec.intermediateGoal = target;
                const std::size_t pathBefore = path.size();
                NodeId lastNode = FreeRegionTree::NO_NODE;
                bool arrived = false;
                for (std::size_t k = 0; k < corridors.size() && !arrived && path.size() == pathBefore && !ptc; ++k)
                {
                    std::vector<CorridorRegion> &corridor = corridors[k];
                    if (corridor.empty())
                        continue;
                    if (goalInReach && !chosen.sequence.regions[2].isEmpty())
                        corridor.push_back({chosen.sequence.regions[2], chosen.id});
                    arrived = drive(m, sensor, std::move(corridor), target, rec, robotArea, lastNode);
                }
                moved = path.size() > pathBefore;
                rec.optimizationSucceeded = arrived;
                if (arrived)
                    current = choice.node;
                else if (ptc)  // stopped on the way (the node is not to blame): the next cycle returns
                    break;
                else
                {
                    ++stats.optimizationFailures;
                    // The global choice gives a node whose drive got under way another try from where the robot
                    // stopped, nearer and with a fresher scan; a node that failed again, or at once, is dead.
                    if (goalSelection == GoalSelectionMode::Global && moved && ++driveFailures[choice.node] < 2)
                        tree->markOpenAgain(choice.node);
                    else
                        tree->markDead(choice.node, ConvexPolygon());
                    // Stopped on the way: continue from the node whose region holds the robot (one already
                    // expanded, so the next cycle selects again from there).
                    if (moved && lastNode != FreeRegionTree::NO_NODE)
                    {
                        // Through the graph the last region may belong to any node: its own or its parent's.
                        const NodeId fallback = goalSelection != GoalSelectionMode::Paper
                                                    ? tree->node(lastNode).parent
                                                    : tree->node(choice.node).parent;
                        current =
                            tree->node(lastNode).expanded || fallback == FreeRegionTree::NO_NODE ? lastNode : fallback;
                    }
                }
            }
            stats.cycleMs.push_back(stats.treeConstructionMs.back() + stats.goalSelectionMs.back() +
                                    stats.trajectoryOptimizationMs.back());
            ++stats.replans;
            record(rec);
            history.push_back(std::move(rec));
            replans = stats.replans;
            nodes = static_cast<int>(tree->size());
        }
        return Outcome::Stopped;
    }
}  // namespace ompl_frtree
