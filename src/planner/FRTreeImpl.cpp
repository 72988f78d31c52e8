#include "FRTreeImpl.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <optional>
#include <utility>

#include "ompl_frtree/adapter/StatePose.h"

namespace ob = ompl::base;

namespace ompl_frtree
{
    using frtree_detail::Clock;
    using frtree_detail::msSince;

    namespace
    {
        // Turns to face a chosen target outside the field of view, at most, per replanning cycle.
        constexpr int kMaxFacings = 2;
        // A place to stand for a goal in no free region counts when it is within this share of the tolerance.
        constexpr double kGoalStandShare = 0.9;
        // ... and lies this far (m) inside the optimizer's margin, so that rounding never puts it outside.
        constexpr double kGoalStandInset = 1e-6;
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
        const auto holds = [this](const ConvexPolygon &r) { return holdsRobot(r); };
        if (!fullView && robot.model == RobotModel::Omnidirectional)
        {
            // A narrow view can leave a sliver about the robot (facing an obstacle up close): take the largest region
            // that holds it, among these and the one the last trajectory ended in, so it can hand over behind it.
            // A unicycle keeps the own place first: it reaches along the heading, the way a unicycle can drive.
            ConvexPolygon best = holds(fallback) ? fallback : ConvexPolygon();
            for (const auto &candidate : candidates)
            {
                ConvexPolygon region = candidate();
                if (holds(region) && (best.isEmpty() || region.area() > best.area()))
                    best = std::move(region);
            }
            return best.isEmpty() ? fallback : best;
        }
        for (const auto &candidate : candidates)
        {
            ConvexPolygon region = candidate();
            if (holds(region))
                return region;
        }
        return fallback;
    }

    std::vector<CorridorRegion> FRTree::Impl::graphCorridor(NodeId target) const
    {
        // The shortest route of known free regions from the robot to the node's Q_B, across branches.
        std::vector<CorridorRegion> corridor;
        if (target >= passageEnd.size() || passageEnd[target] == RegionGraph::NO_REGION)
            return corridor;
        for (RegionId id : graph->routeTo(passageEnd[target]).regions)
            corridor.push_back({graph->region(id), graph->owner(id)});
        builder->startFromRobot(corridor, pose);
        return corridor;
    }

    void FRTree::Impl::startGlobalChoice(const Box2 &bounds)
    {
        graph = std::make_unique<RegionGraph>(robot.footprint, optimizerParams.margin);
        // Inflate seen points by half the robot's width less 0.75 cells: every gap it can pass stays open.
        CostToGoParams params;
        params.resolution = costToGoResolution;
        params.inflation = std::max(0.0, 0.5 * robot.footprint.minimumWidth() - 0.75 * costToGoResolution);
        params.room = robot.footprint.circumscribedRadius();
        params.tightCost = costToGoTightCost;
        // Exact: no pose with its origin between two points nearer than this keeps the margin from both.
        if (closeNarrowGaps)
            params.closedGap = robot.footprint.originChordBound() + 2.0 * optimizerParams.margin;
        field = std::make_unique<CostToGoField>(bounds, params);
        passageEnd.clear();
        lastRobotArea = RegionGraph::NO_REGION;
        searchedFrom = Pose2(NAN, NAN, NAN);
    }

    void FRTree::Impl::updateGlobalChoice(const ConvexPolygon &robotArea, NodeId current)
    {
        // This cycle's obstacles and free region around the robot, and the passages of nodes new to the choice.
        // With a limited view the graph's joins stay at the evenly spread headings: along the edges too, the
        // shipped forests lost the Jackal-like robot and the 90 degree view (docs/benchmarks.md).
        graph->setAlongEdges(corridorParams.placementAlongEdges && fullView);
        addRobotArea(robotArea, current);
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
        searchedFrom = pose;
    }

    std::vector<Eigen::Vector2d> FRTree::Impl::guideWay() const
    {
        if (!guideDirection || goalSelection != GoalSelectionMode::Global)
            return {};
        return field->wayFrom(scan.pose.position(), scan.maxRange);
    }

    bool FRTree::Impl::avoidPinch(const TreeNode &failed, PruneReason reason, const std::vector<Eigen::Vector2d> &way,
                                  const Eigen::Vector2d &goal)
    {
        // A pinch is a gap narrower than the footprint's minimum width plus 10 cm, which the field, kept
        // optimistic, leaves open although the footprint may not pass. Its cost covers about the gap's width, and
        // at most three failures add up there, so a gap that is the only way stays a way.
        constexpr double kTighterThan = 0.05, kRadius = 0.15, kFailures = 3.0;
        // A failed hand-over out of the robot's own region tells of where the robot stands, not of the way.
        const bool atTheRobot =
            reason == PruneReason::HandOver && failed.id < handOverFailedAt.size() && handOverFailedAt[failed.id] == 0;
        if (!testsTheFootprint(reason) || atTheRobot)
            return false;
        const std::optional<Eigen::Vector2d> pinch = tightestPoint(way, failed.direction.freeLength);
        if (!pinch || field->room(*pinch) > 0.5 * robot.footprint.minimumWidth() + kTighterThan)
            return false;
        OMPL_DEBUG("FRTree: the guide's child %zu failed (%s): its way's pinch (%.2f, %.2f) has %.3f m of room",
                   failed.id, toString(reason), pinch->x(), pinch->y(), field->room(*pinch));
        field->addPassageCost(*pinch, kRadius, guidePinchCost, kFailures * guidePinchCost);
        field->update(goal);
        return true;
    }

    std::optional<Eigen::Vector2d> FRTree::Impl::tightestPoint(const std::vector<Eigen::Vector2d> &way,
                                                               double length) const
    {
        // Sampled every quarter cell along the first length of the way.
        const double step = 0.25 * field->resolution();
        double walked = 0.0, least = std::numeric_limits<double>::infinity();
        std::optional<Eigen::Vector2d> pinch;
        for (std::size_t k = 1; k < way.size() && walked < length; ++k)
        {
            const Eigen::Vector2d a = way[k - 1], b = way[k];
            const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
            for (int s = 1; s <= steps && walked < length; ++s)
            {
                const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(s) / steps);
                walked += (b - a).norm() / steps;
                if (field->room(p) < least)
                {
                    least = field->room(p);
                    pinch = p;
                }
            }
        }
        return pinch;
    }

    ExpansionView FRTree::Impl::expansionView(std::vector<Eigen::Vector2d> &way, const Eigen::Vector2d &goal)
    {
        ExpansionView view{&boundary, fullView, guideWay(), {}};
        way = view.guideWay;
        if (!way.empty() && guidePinchCost > 0.0)
            view.nextGuideWay = [this, &way, goal](const TreeNode &failed, PruneReason reason)
            {
                way = avoidPinch(failed, reason, way, goal) ? guideWay() : std::vector<Eigen::Vector2d>();
                return way;
            };
        return view;
    }

    void FRTree::Impl::addRobotArea(const ConvexPolygon &robotArea, NodeId current)
    {
        // The robot area is the last cycle's region again when this scan gave none that holds the footprint.
        if (lastRobotArea == RegionGraph::NO_REGION || graph->region(lastRobotArea).vertices() != robotArea.vertices())
            lastRobotArea = graph->add(robotArea, current);
    }

    void FRTree::Impl::searchFromRobot(const ConvexPolygon &robotArea, NodeId current)
    {
        // Turning to look moves the robot: the drives of the global choice start from where it stands now.
        if (goalSelection == GoalSelectionMode::Paper || pose == searchedFrom)
            return;
        addRobotArea(robotArea, current);
        graph->search(pose, -optimizerParams.margin);
        searchedFrom = pose;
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

    std::optional<Eigen::Vector2d> FRTree::Impl::goalTarget(const TreeNode &chosen, const Eigen::Vector2d &goal) const
    {
        const auto &regions = chosen.sequence.regions;
        if (std::any_of(regions.begin(), regions.end(), [&goal](const ConvexPolygon &q) { return q.contains(goal); }))
            return goal;
        // A goal against a wall or an obstacle lies in no free region, yet the robot may stand within the tolerance
        // of it: aim at the nearest such place (a tenth of the tolerance to spare for where the trajectory ends).
        std::optional<Eigen::Vector2d> best;
        double nearest = kGoalStandShare * goalTolerance;
        for (const ConvexPolygon &q : regions)
        {
            // Where q holds the robot, its position lies within the footprint's reach of q: a region farther from
            // the goal than that plus the best so far holds no nearer place (the usual case, far from the goal).
            if (q.isEmpty() || (q.nearestPoint(goal) - goal).norm() - robot.footprint.circumscribedRadius() >= nearest)
                continue;
            for (const double yaw : {pose.yaw, chosen.direction.angle})
            {
                const ConvexPolygon stands = ConvexPolygon::fromHalfPlanes(
                    q.footprintPositionRows(robot.footprint, yaw, optimizerParams.margin + kGoalStandInset),
                    q.boundingBox());
                if (stands.isEmpty())
                    continue;
                const Eigen::Vector2d p = stands.nearestPoint(goal);
                if ((p - goal).norm() < nearest)
                {
                    nearest = (p - goal).norm();
                    best = p;
                }
            }
        }
        return best;
    }

    void FRTree::Impl::endAtGoal(std::vector<CorridorRegion> &corridor, const TreeNode &chosen,
                                 const Eigen::Vector2d &goal) const
    {
        // The trajectory ends in the corridor's last region: the first that holds the robot at the goal (heading as
        // now or along the chosen direction), so it stops there instead of driving on past the goal to the
        // direction's last region. Where none does, Q_C is added, as in the paper.
        const auto holdsRobotAtGoal = [&](const ConvexPolygon &q)
        {
            for (const double yaw : {pose.yaw, chosen.direction.angle})
                if (q.containsFootprint(robot.footprint, Pose2(goal.x(), goal.y(), yaw), -optimizerParams.margin))
                    return true;
            return false;
        };
        const auto holder = std::find_if(corridor.begin(), corridor.end(),
                                         [&](const CorridorRegion &c) { return holdsRobotAtGoal(c.region); });
        if (holder != corridor.end())
            corridor.erase(holder + 1, corridor.end());
        else if (!chosen.sequence.regions[2].isEmpty())
            corridor.push_back({chosen.sequence.regions[2], chosen.id});
    }

    FRTree::Impl::DriveOutcome FRTree::Impl::drive(Modules &m, Sensor &sensor, std::vector<CorridorRegion> corridor,
                                                   const Eigen::Vector2d &target, ReplanRecord &rec,
                                                   ConvexPolygon &robotRegionOut, NodeId &lastNode)
    {
        // Long corridors (backtracking) are driven in windows of a few regions, each aiming at the hand-over to
        // the next window. The robot drives on while the next window is planned, which starts in the region of the
        // previous window that holds it then. A plan that fails while the robot is under way is no verdict on the
        // corridor: the robot brakes to rest along its trajectory, and the window is planned again from there
        // (where it stood before continuous motion), or for the first window the next cycle decides anew.
        auto failed = [&]
        {
            planReady = false;
            if (!motion)
                return DriveOutcome::Failed;
            OMPL_DEBUG("FRTree: the plan failed while the robot was under way: it brakes to rest");
            brakeToRest(sensor);
            return DriveOutcome::Braked;
        };
        if (!builder->bridgeHandOvers(corridor, corridorView()))
        {
            OMPL_DEBUG("FRTree: the footprint does not fit in a hand-over of the corridor");
            return failed();
        }
        // first..: this window; previousFirst..windowEnd: the window driven before (none yet: both 0).
        std::size_t first = 0, previousFirst = 0, windowEnd = 0;
        bool driven = false;
        while (true)
        {
            if (!planReady)
                startPlan(sensor);  // the first window's plan started with the cycle
            if (driveOn)
                first = holdingRegion(corridor, previousFirst, first);
            // The whole window, then shorter ones aiming nearer; the view anew, as the robot has moved.
            const std::vector<CorridorWindow> attempts =
                builder->windowAttempts(corridor, first, target, corridorView());
            const auto t0 = Clock::now();
            std::size_t last = attempts.front().last;
            CorridorProblem problem;
            OptimizationResult result;
            for (std::size_t k = 0; k < attempts.size() && !result.success && result.message != "stopped"; ++k)
            {
                if (k > 0 && attempts[k].last == attempts[k - 1].last && attempts[k].target == attempts[k - 1].target)
                    continue;
                last = attempts[k].last;
                problem = CorridorBuilder::windowProblem(corridor, first, last, attempts[k].target, pose, velocity);
                result = m.optimizer.solve(problem);
            }
            if (!result.success && result.message != "stopped")
                result = m.patientOptimizer.solve(problem);
            refuseUnsafe(result);
            stats.trajectoryOptimizationMs.back() += msSince(t0);
            const bool final = last + 1 == corridor.size();
            if (!result.success)
            {
                OMPL_DEBUG("FRTree: trajectory optimization failed (%zu regions, start slack %.4f m): %s",
                           problem.corridor.size(), problem.corridor.front().footprintSlack(robot.footprint, pose),
                           result.message.c_str());
                const bool underWay = motion.has_value();
                const DriveOutcome outcome = failed();
                if (!driven || !underWay || result.message == "stopped")
                    return outcome;
                first = previousFirst = windowEnd;  // at rest where the last window ended, as without driving on
                continue;
            }
            rec.corridor.insert(rec.corridor.end(), problem.corridor.begin(), problem.corridor.end());
            double scanMs = 0.0;
            const bool completed = execute(sensor, result.trajectory, scanMs, driveOn);
            stats.scanMs.push_back(scanMs);
            // Stopped short (an emergency stop), the robot stands in an earlier region of the window than its last:
            // the next cycle starts from the region that holds it, or every drive would start outside region 0.
            const std::size_t holder = completed ? last : holdingRegion(corridor, first, last);
            robotRegionOut = corridor[holder].region;
            lastNode = corridor[holder].node;
            drivenCorridor.assign(corridor.begin(), corridor.begin() + static_cast<std::ptrdiff_t>(last) + 1);
            if (!completed)
                return DriveOutcome::Failed;
            if (final)
                return DriveOutcome::Arrived;
            driven = true;
            previousFirst = first;
            first = windowEnd = last;
        }
    }

    void FRTree::Impl::driveFailed(NodeId node, bool moved)
    {
        // The global choice gives a node another try: one whose drive got under way from where the robot stopped,
        // nearer and with a fresher scan; one that failed at once from elsewhere, once the robot has moved (the
        // spot may be to blame, not the node). A node that failed twice is dead; with Algorithm 2 at once.
        driveFailures.resize(tree->size(), 0);
        reopenedEarly.resize(tree->size(), PruneReason::None);
        const bool lastTry = goalSelection != GoalSelectionMode::Global || ++driveFailures[node] >= kDriveTries;
        if (lastTry && reopenedEarly[node] != PruneReason::None)
        {
            // Reopened early (reopenPromising) and failed: pruned again, not dead, so the tree's exhaustion can still
            // reopen it, as it would have without the early try.
            tree->markPruned(node, std::exchange(reopenedEarly[node], PruneReason::None));
            driveFailures[node] = 0;
        }
        else if (lastTry)
            tree->markDead(node, ConvexPolygon());
        else if (moved)
            tree->markOpenAgain(node);
        else
            failedHere.push_back(node);
    }

    void FRTree::Impl::reopenFailedHere()
    {
        for (const NodeId n : failedHere)
            if (tree->node(n).status == NodeStatus::Visited && !tree->node(n).expanded)
                tree->markOpenAgain(n);
        failedHere.clear();
    }

    bool FRTree::Impl::retreat(Modules &m, Sensor &sensor, ReplanRecord &rec, ConvexPolygon &robotArea, NodeId &current)
    {
        // Drives to several nodes failed at once from here (a spot the robot fits only as it came in): back the
        // way it came, from the last of that way's regions that holds it to where the way started.
        if (!drivenWay || drivenWay->back)
            return false;
        const std::vector<CorridorRegion> &way = drivenWay->corridor;
        const auto holding =
            std::find_if(way.rbegin(), way.rend(), [this](const CorridorRegion &c) { return holdsRobot(c.region); });
        if (holding == way.rend())
            return false;
        std::vector<CorridorRegion> back(holding, way.rend());
        OMPL_DEBUG("FRTree: every drive from (%.2f, %.2f) failed at once: back the way it came (%zu regions)", pose.x,
                   pose.y, back.size());
        const std::size_t plansBefore = plans.size();
        NodeId lastNode = FreeRegionTree::NO_NODE;
        drive(m, sensor, std::move(back), drivenWay->from.position(), rec, robotArea, lastNode);
        if (plans.size() == plansBefore)
            return false;
        ++stats.retreats;
        drivenWay->back = true;
        current = drivenWay->node;
        reopenFailedHere();
        return true;
    }

    namespace
    {
        // Pruned because its regions seemed too tight for the footprint (not for where it leads).
        bool prunedAsTight(const TreeNode &n)
        {
            const PruneReason r = n.pruneReason;
            return n.status == NodeStatus::Pruned && (r == PruneReason::Area || r == PruneReason::NarrowPassage ||
                                                      r == PruneReason::RegionWidth || r == PruneReason::HandOver);
        }

        // The verdicts of an expansion for the debug log, " reason" per child (" guide:reason" for the guide's).
        std::string verdictList(const FreeRegionTree &tree, const PruneReport &report)
        {
            std::string list;
            for (const ChildVerdict &v : report.verdicts)
                list += std::string(tree.node(v.node).direction.rule == DirectionRule::Guide ? " guide:" : " ") +
                        toString(v.reason);
            return list;
        }
    }  // namespace

    bool FRTree::Impl::returnToExpand(Modules &m, Sensor &sensor, NodeId &current, ReplanRecord &rec,
                                      ConvexPolygon &robotArea)
    {
        // The tree is exhausted with the goal unreached, but the way on may pass where a node's children were
        // pruned as too tight for the footprint: back to the most promising such node (the way there plus the
        // weighted cost-to-go of its best pruned child; each node once), to judge its openings again there with a
        // fresh scan and only the tests the drive needs (expandAgain).
        if (goalSelection == GoalSelectionMode::Paper)
            return false;
        expandedAgain.resize(tree->size(), false);
        for (const auto &[cost, node] : tightPlaces())
        {
            expandedAgain[node] = true;
            OMPL_DEBUG("FRTree: the tree is exhausted; back to node %zu (cost %.2f) to expand it again", node, cost);
            if (holdsRobot(anchors[node]) || driveBackTo(m, sensor, current, node, rec, robotArea))
            {
                current = node;
                expandAgainAt = node;
                return true;
            }
        }
        return false;
    }

    std::vector<std::pair<double, NodeId>> FRTree::Impl::tightPlaces() const
    {
        // Expanded nodes not yet expanded again with children pruned as too tight, cheapest first: the straight way
        // there plus the weighted cost-to-go of the best such child (one the seen obstacles enclose comes last).
        std::vector<std::pair<double, NodeId>> places;
        const auto estimate = [this](const Eigen::Vector2d &p) { return field->costToGo(p); };
        for (const TreeNode &n : tree->nodes())
        {
            if (!n.expanded || expandedAgain[n.id] || n.id >= anchors.size() || anchors[n.id].isEmpty())
                continue;
            double promise = std::numeric_limits<double>::infinity();
            for (const NodeId c : n.children)
            {
                if (!prunedAsTight(tree->node(c)))
                    continue;
                promise = std::min(promise, IntermediateGoalSelection::costToGo(tree->node(c), goalPosition, estimate));
            }
            if (std::isfinite(promise))
                places.emplace_back((n.replanPoint - pose.position()).norm() + costToGoWeight * promise, n.id);
        }
        std::sort(places.begin(), places.end());
        return places;
    }

    bool FRTree::Impl::reopenPromising(const Modules &m, double chosenCost)
    {
        // A child pruned to keep the search forward-looking may promise far more than every open node: one near
        // the goal, behind the robot's way in. Waiting for the tree's exhaustion drives the whole forest first.
        if (goalSelection != GoalSelectionMode::Global || reopenGain <= 0.0)
            return false;
        reconsidered.resize(tree->size(), false);
        reopenedEarly.resize(tree->size(), PruneReason::None);
        const auto estimate = [this](const Eigen::Vector2d &p) { return field->costToGo(p); };
        std::vector<std::pair<double, NodeId>> promising;
        for (const TreeNode &n : tree->nodes())
        {
            if (reconsidered[n.id] || !DynamicTreeUpdate::prunedByHeuristic(*tree, n.id))
                continue;
            const double cost = (n.replanPoint - pose.position()).norm() +
                                costToGoWeight * IntermediateGoalSelection::costToGo(n, goalPosition, estimate);
            if (cost + reopenGain <= chosenCost)
                promising.emplace_back(cost, n.id);
        }
        std::sort(promising.begin(), promising.end());
        bool reopened = false;
        for (const auto &[cost, id] : promising)
        {
            reconsidered[id] = true;
            const PruneReason reason = tree->node(id).pruneReason;
            if (m.update.reconsiderChild(*tree, id))
            {
                reopened = true;
                reopenedEarly[id] = reason;
                OMPL_DEBUG("FRTree: pruned child %zu (estimate %.2f) reopened: the choice costs %.2f", id, cost,
                           chosenCost);
            }
        }
        return reopened;
    }

    void FRTree::Impl::expandAgain(Modules &m, NodeId node, const Eigen::Vector2d &goal)
    {
        // Only what the drive to C(Q_B) needs is tested (TreeParams::onlyTheDrive), and no direction is dropped as
        // backward. A settled node comes back to life for its new children; its dead-end region stays in D.
        expandAgainAt = FreeRegionTree::NO_NODE;
        if (tree->node(node).status == NodeStatus::Dead)
            tree->markVisited(node, ConvexPolygon());
        const ExpansionReport report =
            m.lastResortUpdate.addView(*tree, node, scan, goal, ExpansionView{&boundary, true, {}, {}});
        ++stats.expansionsAgain;
        OMPL_DEBUG("FRTree: node %zu expanded again: %zu directions, kept %zu:%s", node, report.directions.size(),
                   report.prune.kept().size(), verdictList(*tree, report.prune).c_str());
    }

    std::size_t FRTree::Impl::holdingRegion(const std::vector<CorridorRegion> &corridor, std::size_t from,
                                            std::size_t to) const
    {
        // The last region of corridor[from..to] that holds the robot where it stands now (to if none does): where
        // it drove on past the end of the previous window, or stopped short of the end of this one.
        auto holds = [&](std::size_t i) { return holdsRobot(corridor[i].region); };
        std::size_t holding = to;
        while (holding > from && !holds(holding))
            --holding;
        return holds(holding) ? holding : to;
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

    void FRTree::Impl::refuseUnsafe(OptimizationResult &result)
    {
        // The last word on a plan, at every pose the robot will drive through (execute densifies the same way).
        if (!result.success)
            return;
        const std::vector<Pose2> poses =
            result.trajectory.densify(optimizerParams.denseStep, optimizerParams.denseYawStep);
        // The footprint touches no point the latest scans returned: a region made before a point was seen (an
        // obstacle seen late, up close) may hold it.
        std::vector<Eigen::Vector2d> hits;
        for (const SeenPlace &recent : recentScans)
        {
            const std::vector<Eigen::Vector2d> scanHits = recent.scan.hitPoints();
            hits.insert(hits.end(), scanHits.begin(), scanHits.end());
        }
        const frtree_detail::PointsByX seen(std::move(hits));
        const auto met = std::find_if(poses.begin(), poses.end(),
                                      [&](const Pose2 &q) { return seen.meets(robot.footprint, q, 0.0); });
        if (met != poses.end())
        {
            const Pose2 &q = *met;
            OMPL_DEBUG("FRTree: the trajectory meets a point seen at (%.2f, %.2f, %.2f): refused", q.x, q.y, q.yaw);
            result.success = false;
            result.message = "the footprint meets a point the sensor returned";
            ++stats.obstacleRefusals;
            return;
        }
        // A limited view's regions rest on a few recent views (and a bridge on this cycle's): it stays within what
        // every scan so far saw free, and the places the robot stood on.
        if (fullView || !seenArea)
            return;
        const std::size_t outside = seenArea->firstPoseOutside(robot.footprint, poses);
        if (outside == poses.size())
            return;
        const Pose2 &q = poses[outside];
        OMPL_DEBUG("FRTree: the trajectory leaves what was seen free at (%.2f, %.2f, %.2f): refused", q.x, q.y, q.yaw);
        result.success = false;
        result.message = "the footprint leaves what the sensor saw free";
        ++stats.unseenRefusals;
    }

    CorridorView FRTree::Impl::corridorView() const
    {
        // Bridges grow against this cycle's boundary, only where the recent scans saw free space.
        return CorridorView{pose, fullView, &boundary,
                            [this](const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return seenFree(a, b); }};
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
        handOverFailedAt.resize(tree->size(), kNoHandOverFailed);
        handOverFailedAt[child] = kNoHandOverFailed;
        if (!builder->bridgeHandOvers(walk, corridorView(), &handOverFailedAt[child]))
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
        RegionSequenceParams sequenceRules = sequenceParams;
        if (handOverRepair)
        {
            sequenceRules.handOverArea = treeParams.areaSafetyFactor * robot.footprint.area();
            sequenceRules.handOverWidth = robot.footprint.minimumWidth() + treeParams.passageClearance;
        }
        if (directionAwareRegions)
            sequenceRules.tiltWidth = robot.footprint.minimumWidth() + treeParams.passageClearance;
        TreeParams lastResortRules = treeRules;
        lastResortRules.onlyTheDrive = true;
        lastResortRules.backwardAngle = M_PI;
        Modules m{DynamicTreeUpdate(robot.footprint, treeRules, featureParams, directionParams, sequenceRules),
                  IntermediateGoalSelection(treeRules), CorridorOptimizer(robot, optimizerParams),
                  CorridorOptimizer(robot, patientParams()),
                  DynamicTreeUpdate(robot.footprint, lastResortRules, featureParams, directionParams, sequenceRules)};
        const auto passage = [this](const FreeRegionTree &, NodeId child) { return buildPassage(child); };
        m.update.setTraversabilityCheck(passage);
        m.lastResortUpdate.setTraversabilityCheck(passage);
        // The termination condition also ends an optimization under way (between Ipopt iterations), so solve()
        // returns soon after it fires, whatever the length of the corridor being driven.
        m.optimizer.setStopRequest([&ptc] { return ptc(); });
        m.patientOptimizer.setStopRequest([&ptc] { return ptc(); });
        builder = std::make_unique<CorridorBuilder>(robot.footprint, optimizerParams.margin,
                                                    sequenceParams.decomposition, corridorParams);
        tree = std::make_unique<FreeRegionTree>(start.position());
        if (goalSelection != GoalSelectionMode::Paper)
            startGlobalChoice(bounds);
        seenArea.emplace(bounds);
        pose = start;
        path.assign(1, start);
        timedPath.assign(1, TimedState{start, 0.0, Eigen::Vector3d::Zero()});
        velocity.setZero();
        motion.reset();
        planReady = false;
        goalPosition = goal;
        driveFailures.clear();
        drivenWay.reset();
        failedHere.clear();
        expandedAgain.clear();
        reconsidered.clear();
        reopenedEarly.clear();
        expandAgainAt = FreeRegionTree::NO_NODE;
        NodeId current = tree->root();
        ConvexPolygon robotArea;  // the region holding the robot (empty before the first scan)

        for (unsigned int cycle = 0; cycle < maxReplans; ++cycle)
        {
            // A navigation ends with the robot at rest (it brakes along its trajectory).
            if ((pose.position() - goal).norm() <= goalTolerance)
                return brakeToRest(sensor), Outcome::Reached;
            if (ptc)
                return brakeToRest(sensor), Outcome::Stopped;
            if (!fullView)
                brakeToRest(sensor);  // it looks around from rest
            ReplanRecord rec;
            rec.pose = pose;
            auto t0 = Clock::now();
            scan = scanAt(sensor, pose);
            stats.scanMs.push_back(msSince(t0));
            rec.sensorPose = scan.pose;
            for (std::size_t i = 0; i < scan.size(); ++i)
                rec.scanPoints.push_back(scan.endpoint(i));
            // The plan starts with the scan; the robot drives on meanwhile, so this cycle decides from where the
            // robot will be when the plan takes over (the latency is fixed: known in advance).
            startPlan(sensor);

            // Algorithm 1 at the node the robot reached (a node reached again by backtracking is expanded already).
            t0 = Clock::now();
            boundary = visibleBoundary();
            robotArea = robotRegion(boundary, robotArea);
            if (goalSelection != GoalSelectionMode::Paper)
            {
                field->addObstaclePoints(scan.hitPoints());
                field->update(goal);
            }
            if (!tree->node(current).expanded)
            {
                anchors.resize(tree->size());  // the tree only grows; nodes not expanded have no anchor yet
                anchors[current] = robotArea;
                // With a limited field of view the node is settled only after looking around (lookAround).
                std::vector<Eigen::Vector2d> way;  // the guide's way, the field's next after a pinch
                const ExpansionReport report = m.update.expand(*tree, current, scan, goal, expansionView(way, goal));
                markSeen(current);
                looks[current].pending = !fullView;
                OMPL_DEBUG("FRTree: node %zu at (%.2f, %.2f): %zu feature points, %zu directions, kept %zu:%s", current,
                           pose.x, pose.y, report.featurePoints.size(), report.directions.size(),
                           report.prune.kept().size(), verdictList(*tree, report.prune).c_str());
            }
            if (expandAgainAt == current)
                expandAgain(m, current, goal);
            stats.treeConstructionMs.push_back(msSince(t0));

            // Algorithm 2 (or the global choice), then Eq. (1) in the corridor to the chosen node; a node whose
            // corridor the robot cannot traverse is dead, and the choice is made again.
            t0 = Clock::now();
            if (goalSelection != GoalSelectionMode::Paper)
                updateGlobalChoice(robotArea, current);
            stats.goalSelectionMs.push_back(msSince(t0));
            stats.trajectoryOptimizationMs.push_back(0.0);
            lookAround(m, sensor, current, goal, rec, robotArea);
            bool moved = false;
            int facings = 0;
            while (!moved && !ptc)
            {
                t0 = Clock::now();
                searchFromRobot(robotArea, current);
                const GoalSelectionResult choice = selectGoal(m, current, goal);
                stats.goalSelectionMs.back() += msSince(t0);
                if (!choice.selected() && !failedHere.empty() && retreat(m, sensor, rec, robotArea, current))
                    break;
                if (!choice.selected())
                {
                    const std::size_t reopened = m.update.reconsiderPruned(*tree).size();
                    OMPL_DEBUG("FRTree: the tree is exhausted; %zu pruned children reopened", reopened);
                    if (reopened > 0)
                        continue;
                    if (returnToLook(m, sensor, current, rec, robotArea))
                        break;  // back at a node with bearings not yet seen: the next cycle looks around there
                    if (returnToExpand(m, sensor, current, rec, robotArea))
                        break;  // back at a node with tight openings: the next cycle expands it again
                }
                if (!choice.selected())
                {
                    for (const NodeId n : failedHere)
                        tree->markDead(n, ConvexPolygon());
                    failedHere.clear();
                    brakeToRest(sensor);
                    record(rec);
                    history.push_back(std::move(rec));
                    return Outcome::Exhausted;
                }
                if (reopenPromising(m, choice.cost))
                {
                    updateGlobalChoice(robotArea, current);
                    continue;  // the reopened children compete with the open nodes
                }
                const TreeNode &chosen = tree->node(choice.node);
                OMPL_DEBUG("FRTree: chose node %zu at (%.2f, %.2f) of %zu candidates: drive %.2f + to go %.2f = %.2f",
                           choice.node, chosen.replanPoint.x(), chosen.replanPoint.y(), choice.candidates.size(),
                           choice.candidates.front().pathLength, choice.candidates.front().costToGo, choice.cost);
                const std::optional<Eigen::Vector2d> goalAim = goalTarget(chosen, goal);
                const bool goalInReach = goalAim.has_value();
                const Eigen::Vector2d target = goalAim.value_or(chosen.replanPoint);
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
                corridors.push_back(builder->buildCorridor(*tree, choice.path, anchors, passages, robotArea, pose));
                rec.chosenNode = static_cast<int>(choice.node);
                rec.intermediateGoal = target;
                const std::size_t plansBefore = plans.size();
                const Pose2 from = pose;
                NodeId lastNode = FreeRegionTree::NO_NODE;
                DriveOutcome outcome = DriveOutcome::Failed;
                for (std::size_t k = 0;
                     k < corridors.size() && outcome == DriveOutcome::Failed && plans.size() == plansBefore && !ptc;
                     ++k)
                {
                    std::vector<CorridorRegion> &corridor = corridors[k];
                    if (corridor.empty())
                        continue;
                    if (goalInReach)
                        endAtGoal(corridor, chosen, target);
                    outcome = drive(m, sensor, std::move(corridor), target, rec, robotArea, lastNode);
                }
                moved = plans.size() > plansBefore;
                if (moved)
                {
                    drivenWay = DrivenWay{std::move(drivenCorridor), from, current, false};
                    reopenFailedHere();
                }
                const bool arrived = outcome == DriveOutcome::Arrived;
                rec.optimizationSucceeded = arrived;
                if (arrived)
                    current = choice.node;
                else if (ptc || (outcome == DriveOutcome::Braked && !moved))
                    break;  // stopped on the way, or braked where it was (the node is not to blame): the next cycle
                else
                {
                    ++stats.optimizationFailures;
                    driveFailed(choice.node, moved);
                    if (!moved && failedHere.size() >= kStuckAfter && retreat(m, sensor, rec, robotArea, current))
                        break;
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
        brakeToRest(sensor);
        return Outcome::Stopped;
    }
}  // namespace ompl_frtree
