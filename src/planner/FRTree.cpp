#include "ompl_frtree/planner/FRTree.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"
#include "ompl_frtree/optimization/CorridorOptimizer.h"
#include "ompl_frtree/planner/StatePose.h"
#include "ompl_frtree/tree/DynamicTreeUpdate.h"
#include "ompl_frtree/tree/FreeRegionTree.h"
#include "ompl_frtree/tree/IntermediateGoalSelection.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_frtree
{
    double median(std::vector<double> values)
    {
        if (values.empty())
            return 0.0;
        const std::size_t mid = values.size() / 2;
        std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
        double m = values[mid];
        if (values.size() % 2 == 0)
            m = 0.5 * (m + *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid)));
        return m;
    }

    namespace
    {
        using Clock = std::chrono::steady_clock;

        double msSince(Clock::time_point t0)
        {
            return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        }

        // A corridor region and the tree node it belongs to (NO_NODE: built around the robot this cycle).
        struct CorridorRegion
        {
            ConvexPolygon region;
            NodeId node;
        };
    }  // namespace

    /** \brief Everything FRTree tunes and everything one navigation accumulates. */
    struct FRTree::Impl
    {
        RobotDescription robot;
        FeaturePointParams featureParams;
        DirectionParams directionParams;
        RegionSequenceParams sequenceParams;
        TreeParams treeParams;
        OptimizerParams optimizerParams;
        double sensorRange{5.0};
        double goalTolerance{0.3};
        unsigned int maxReplans{400};
        /** \brief At most this many regions go into one optimization; longer corridors are driven in windows. */
        std::size_t maxWindowRegions{5};
        /** \brief While driving, rescan every this many metres and stop if the rest of the motion meets a point. */
        double recheckDistance{0.5};
        /** \brief Orientations tried for a region bridging two regions whose overlap cannot hold the footprint. */
        int bridgeOrientations{12};
        /** \brief Bridging regions grow from a thin ellipse: strips as wide as the gap they pass (m). */
        double bridgeShortAxis{0.1};

        Impl()
        {
            // Boundary points 3 cm apart and regions 2 cm from every point (more than half the spacing, so no
            // region crosses the seen boundary), and 5 mm more for the footprint: 2.5 cm in all from what was
            // seen, which leaves a 0.4 m wide robot through a 0.45 m gap.
            treeParams.boundarySpacing = 0.03;
            sequenceParams.decomposition.margin = 0.02;
            optimizerParams.margin = 0.005;
            sequenceParams.decomposition.maxShortAxis = 0.3;
            // Dense forests hide passages the feature points do not point at: where none of the rules' children
            // survives, 36 directions 10 degrees apart are tried (frtree_navigate on the 29 lattice-feasible
            // 1.0 / m^2 forests of seeds 1-30: 13 reached with none, 26 with 36).
            directionParams.sampledDirections = 36;
        }

        // One navigation.
        std::unique_ptr<FreeRegionTree> tree;
        std::vector<Pose2> path;
        std::vector<ReplanRecord> history;
        NavigationStats stats;
        std::vector<ConvexPolygon> anchors;  // per node: the region the robot stood in when it expanded the node
        // Per node: its Q_A and Q_B with the bridging regions their hand-overs needed, from the parent's anchor on
        // (found with the scan the regions were built from, which saw that place best).
        std::vector<std::vector<ConvexPolygon>> passages;

        Eigen::Vector3d velocity{0.0, 0.0, 0.0};
        Pose2 pose;
        mutable std::vector<ob::State *> dataStates;  // states handed out by getPlannerData()

        /** \brief Why a navigation ended. */
        enum class Outcome
        {
            Reached,
            Exhausted,
            Stopped,  // ptc fired or the replanning guard ran out
        };

        Outcome navigate(Sensor &sensor, const Pose2 &start, const Eigen::Vector2d &goal,
                         const ob::PlannerTerminationCondition &ptc, std::atomic<int> &replans,
                         std::atomic<int> &nodes);

    private:
        struct Modules
        {
            DynamicTreeUpdate update;
            IntermediateGoalSelection selection;
            CorridorOptimizer optimizer;
            CorridorOptimizer patientOptimizer;  // more knots and time: the second try after a failed solve
            LineSegmentDecomposition decomposition;
        };

        Scan limitRange(Scan scan) const;
        ConvexPolygon robotRegion(const std::vector<Eigen::Vector2d> &points, const ConvexPolygon &fallback) const;
        double handOverSlack(const ConvexPolygon &a, const ConvexPolygon &b) const;
        std::optional<ConvexPolygon> bridge(const ConvexPolygon &a, const ConvexPolygon &b) const;
        bool bridgeHandOvers(std::vector<CorridorRegion> &corridor) const;
        bool buildPassage(NodeId child);
        std::vector<CorridorRegion> buildCorridor(const TreePath &path, const ConvexPolygon &start) const;
        bool drive(Modules &m, Sensor &sensor, std::vector<CorridorRegion> corridor, const Eigen::Vector2d &target,
                   ReplanRecord &record, ConvexPolygon &robotRegionOut, NodeId &lastNode);
        std::vector<Eigen::Vector2d> boundary;  // this cycle's visible boundary points
        Scan scan;                              // this cycle's scan
        bool seenFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const;
        bool execute(Sensor &sensor, const Trajectory &trajectory, double &scanMs);
        void record(ReplanRecord &r) const;
        OptimizerParams patientParams() const;
        Eigen::Vector2d handOverPlacement(const CorridorRegion &a, const CorridorRegion &b) const;
        CorridorProblem windowProblem(const std::vector<CorridorRegion> &corridor, std::size_t first, std::size_t last,
                                      const Eigen::Vector2d &target) const;
    };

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
        // A free region around the robot from this scan, grown along its long axis; if the footprint does not fit
        // in it (tight spot), the region the last trajectory ended in, which held the footprint and stays free.
        const Footprint &fp = robot.footprint;
        const Eigen::Vector2d axis = 0.5 * fp.circumscribedRadius() * unitVector(pose.yaw);
        LineSegmentDecomposition decomposition(sequenceParams.decomposition);
        ConvexPolygon region = decomposition.decompose(pose.position() - axis, pose.position() + axis, points);
        if (region.containsFootprint(fp, pose, -optimizerParams.margin))
            return region;
        region = decomposition.seed(pose.position(), points, 2.0 * fp.circumscribedRadius());
        if (region.containsFootprint(fp, pose, -optimizerParams.margin))
            return region;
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
        // Start from the last region that already holds the robot: no detour through regions behind it.
        std::size_t first = 0;
        for (std::size_t j = corridor.size(); j-- > 1;)
            if (corridor[j].region.containsFootprint(robot.footprint, pose, -optimizerParams.margin))
            {
                first = j;
                break;
            }
        corridor.erase(corridor.begin(), corridor.begin() + static_cast<std::ptrdiff_t>(first));
        return corridor;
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
                const Scan scan = limitRange(sensor.scan(dense[i - 1]));
                scanMs += msSince(t0);
                const auto hits = scan.hitPoints();
                const double reach = robot.footprint.circumscribedRadius() + optimizerParams.margin;
                for (std::size_t k = i; k < dense.size(); ++k)
                {
                    const ConvexPolygon body = robot.footprint.polygonAt(dense[k]);
                    for (const auto &h : hits)
                        if ((h - dense[k].position()).squaredNorm() <= reach * reach &&
                            body.slack(h) > -optimizerParams.margin)
                            return false;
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
            for (std::size_t k = 0; k < attempts.size() && !result.success; ++k)
            {
                if (k > 0 && attempts[k].first == attempts[k - 1].first && attempts[k].second == attempts[k - 1].second)
                    continue;
                last = attempts[k].first;
                problem = windowProblem(corridor, first, last, attempts[k].second);
                result = m.optimizer.solve(problem);
            }
            if (!result.success)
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
        const FootprintPlacement placement = meet.bestFootprintPlacement(robot.footprint);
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

    bool FRTree::Impl::seenFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
    {
        // Every point of the segment, every 5 cm, is nearer the sensor than the beams on either side of it.
        const int samples = 1 + static_cast<int>(std::ceil((b - a).norm() / 0.05));
        for (int k = 0; k <= samples; ++k)
        {
            const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / samples);
            const Eigen::Vector2d d = p - scan.pose.position();
            const double angle = wrapAngle(std::atan2(d.y(), d.x()) - scan.pose.yaw);
            const auto it = std::lower_bound(scan.angles.begin(), scan.angles.end(), angle);
            if (scan.size() == 0)
                return false;
            const std::size_t hi = it == scan.angles.end() ? 0 : static_cast<std::size_t>(it - scan.angles.begin());
            const std::size_t lo = hi == 0 ? scan.size() - 1 : hi - 1;
            const double reach = std::min(scan.hit(lo) ? scan.ranges[lo] : scan.maxRange,
                                          scan.hit(hi) ? scan.ranges[hi] : scan.maxRange);
            if (d.norm() >= reach - sequenceParams.decomposition.margin)
                return false;
        }
        return true;
    }

    double FRTree::Impl::handOverSlack(const ConvexPolygon &a, const ConvexPolygon &b) const
    {
        return a.intersection(b).bestFootprintPlacement(robot.footprint).slack;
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
        std::vector<CorridorRegion> walk{
            {anchors[c.parent], c.parent}, {c.sequence.regions[0], child}, {c.sequence.regions[1], child}};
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
                                                 const ob::PlannerTerminationCondition &ptc, std::atomic<int> &replans,
                                                 std::atomic<int> &nodes)
    {
        Modules m{DynamicTreeUpdate(robot.footprint, treeParams, featureParams, directionParams, sequenceParams),
                  IntermediateGoalSelection(treeParams),
                  CorridorOptimizer(robot.footprint, robot.model, robot.maxSpeed, robot.maxYawRate, optimizerParams),
                  CorridorOptimizer(robot.footprint, robot.model, robot.maxSpeed, robot.maxYawRate, patientParams()),
                  LineSegmentDecomposition(sequenceParams.decomposition)};
        m.update.setTraversabilityCheck([this](const FreeRegionTree &, NodeId child) { return buildPassage(child); });
        tree = std::make_unique<FreeRegionTree>(start.position());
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
            scan = limitRange(sensor.scan(pose));
            stats.scanMs.push_back(msSince(t0));
            for (std::size_t i = 0; i < scan.size(); ++i)
                rec.scanPoints.push_back(scan.endpoint(i));

            // Algorithm 1 at the node the robot reached (a node reached again by backtracking is expanded already).
            t0 = Clock::now();
            boundary = visibleBoundaryPoints(scan, treeParams.boundarySpacing);
            robotArea = robotRegion(boundary, robotArea);
            if (!tree->node(current).expanded)
            {
                if (anchors.size() < tree->size())
                    anchors.resize(tree->size());
                anchors[current] = robotArea;
                const ExpansionReport report = m.update.expand(*tree, current, scan, goal);
                std::string verdicts;
                for (const auto &v : report.prune.verdicts)
                    verdicts += std::string(" ") + toString(v.reason);
                OMPL_DEBUG("FRTree: node %zu at (%.2f, %.2f): %zu feature points, %zu directions, kept %zu:%s", current,
                           pose.x, pose.y, report.featurePoints.size(), report.directions.size(),
                           report.prune.kept().size(), verdicts.c_str());
            }
            anchors.resize(tree->size());
            stats.treeConstructionMs.push_back(msSince(t0));

            // Algorithm 2, then Eq. (1) in the corridor to the chosen node; a node whose corridor the robot cannot
            // traverse is dead, and the choice is made again.
            stats.goalSelectionMs.push_back(0.0);
            stats.trajectoryOptimizationMs.push_back(0.0);
            bool moved = false;
            while (!moved && !ptc)
            {
                t0 = Clock::now();
                const GoalSelectionResult choice = m.selection.select(*tree, current, goal);
                stats.goalSelectionMs.back() += msSince(t0);
                if (!choice.selected())
                {
                    const std::size_t reopened = m.update.reconsiderPruned(*tree).size();
                    OMPL_DEBUG("FRTree: the tree is exhausted; %zu pruned children reopened", reopened);
                    if (reopened > 0)
                        continue;
                }
                if (!choice.selected())
                {
                    record(rec);
                    history.push_back(std::move(rec));
                    return Outcome::Exhausted;
                }
                const TreeNode &chosen = tree->node(choice.node);
                const bool goalInReach = std::any_of(chosen.sequence.regions.begin(), chosen.sequence.regions.end(),
                                                     [&goal](const ConvexPolygon &q) { return q.contains(goal); });
                const Eigen::Vector2d target = goalInReach ? goal : chosen.replanPoint;
                std::vector<CorridorRegion> corridor = buildCorridor(choice.path, robotArea);
                if (goalInReach && !chosen.sequence.regions[2].isEmpty())
                    corridor.push_back({chosen.sequence.regions[2], chosen.id});
                rec.chosenNode = static_cast<int>(choice.node);
                rec.intermediateGoal = target;
                const std::size_t pathBefore = path.size();
                NodeId lastNode = FreeRegionTree::NO_NODE;
                const bool arrived = drive(m, sensor, std::move(corridor), target, rec, robotArea, lastNode);
                moved = path.size() > pathBefore;
                rec.optimizationSucceeded = arrived;
                if (arrived)
                    current = choice.node;
                else
                {
                    ++stats.optimizationFailures;
                    tree->markDead(choice.node, ConvexPolygon());
                    // Stopped on the way: continue from the node whose region holds the robot (one already
                    // expanded, so the next cycle selects again from there).
                    if (moved && lastNode != FreeRegionTree::NO_NODE)
                        current = tree->node(lastNode).expanded ? lastNode : tree->node(choice.node).parent;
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

    FRTree::FRTree(const ob::SpaceInformationPtr &si) : ob::Planner(si, "FRTree"), impl_(std::make_unique<Impl>())
    {
        specs_.approximateSolutions = true;
        specs_.directed = true;
        specs_.canReportIntermediateSolutions = false;

        declareParam<double>("sensor_range", this, &FRTree::setSensorRange, &FRTree::getSensorRange, "0.5:0.5:30.");
        declareParam<double>("theta0", this, &FRTree::setTheta0, &FRTree::getTheta0, "0.1:0.1:3.14");
        declareParam<double>("direction_bias", this, &FRTree::setDirectionBias, &FRTree::getDirectionBias,
                             "0.:0.01:0.5");
        declareParam<double>("min_direction_angle", this, &FRTree::setMinDirectionAngle, &FRTree::getMinDirectionAngle,
                             "0.:0.05:1.5");
        declareParam<double>("backward_angle", this, &FRTree::setBackwardAngle, &FRTree::getBackwardAngle,
                             "0.1:0.1:3.14");
        declareParam<double>("max_speed", this, &FRTree::setMaxSpeed, &FRTree::getMaxSpeed, "0.1:0.1:5.");
        declareParam<double>("max_yaw_rate", this, &FRTree::setMaxYawRate, &FRTree::getMaxYawRate, "0.1:0.1:6.");
        declareParam<unsigned int>("knots", this, &FRTree::setKnots, &FRTree::getKnots, "5:1:60");
        declareParam<double>("goal_tolerance", this, &FRTree::setGoalTolerance, &FRTree::getGoalTolerance,
                             "0.01:0.01:2.");
        declareParam<double>("safety_margin", this, &FRTree::setSafetyMargin, &FRTree::getSafetyMargin, "0.:0.005:0.2");
        declareParam<unsigned int>("sampled_directions", this, &FRTree::setSampledDirections,
                                   &FRTree::getSampledDirections, "0:1:360");
        declareParam<unsigned int>("max_replans", this, &FRTree::setMaxReplans, &FRTree::getMaxReplans, "1:1:5000");

        addPlannerProgressProperty("replans INTEGER", [this] { return std::to_string(progressReplans_.load()); });
        addPlannerProgressProperty("tree nodes INTEGER", [this] { return std::to_string(progressNodes_.load()); });
    }

    FRTree::~FRTree()
    {
        freeDataStates();
    }

    // ---------------------------------------------------------------------------------------------- parameters

    void FRTree::setRobot(const RobotDescription &robot)
    {
        impl_->robot = robot;
    }
    const RobotDescription &FRTree::getRobot() const
    {
        return impl_->robot;
    }

    namespace
    {
        // Parameter setters reject what would break the planner, naming the parameter.
        void requirePositive(double value, const char *name)
        {
            if (!(value > 0.0) || !std::isfinite(value))
                throw ompl::Exception("FRTree", std::string("parameter ") + name + " must be a positive number");
        }
    }  // namespace

    void FRTree::setSensorRange(double range)
    {
        requirePositive(range, "sensor_range");
        impl_->sensorRange = range;
    }
    double FRTree::getSensorRange() const
    {
        return impl_->sensorRange;
    }
    void FRTree::setTheta0(double theta0)
    {
        requirePositive(theta0, "theta0");
        impl_->directionParams.theta0 = theta0;
    }
    double FRTree::getTheta0() const
    {
        return impl_->directionParams.theta0;
    }
    void FRTree::setDirectionBias(double alpha)
    {
        impl_->directionParams.bias = alpha;
    }
    double FRTree::getDirectionBias() const
    {
        return impl_->directionParams.bias;
    }
    void FRTree::setMinDirectionAngle(double angle)
    {
        impl_->directionParams.minAngle = angle;
    }
    double FRTree::getMinDirectionAngle() const
    {
        return impl_->directionParams.minAngle;
    }
    void FRTree::setBackwardAngle(double angle)
    {
        requirePositive(angle, "backward_angle");
        impl_->treeParams.backwardAngle = angle;
    }
    double FRTree::getBackwardAngle() const
    {
        return impl_->treeParams.backwardAngle;
    }
    void FRTree::setMaxSpeed(double speed)
    {
        requirePositive(speed, "max_speed");
        impl_->robot.maxSpeed = speed;
    }
    double FRTree::getMaxSpeed() const
    {
        return impl_->robot.maxSpeed;
    }
    void FRTree::setMaxYawRate(double rate)
    {
        requirePositive(rate, "max_yaw_rate");
        impl_->robot.maxYawRate = rate;
    }
    double FRTree::getMaxYawRate() const
    {
        return impl_->robot.maxYawRate;
    }
    void FRTree::setKnots(unsigned int knots)
    {
        if (knots < 5)
            throw ompl::Exception("FRTree", "parameter knots must be at least 5");
        impl_->optimizerParams.maxSteps = static_cast<int>(knots);
        impl_->optimizerParams.minSteps = std::min(impl_->optimizerParams.minSteps, static_cast<int>(knots));
    }
    unsigned int FRTree::getKnots() const
    {
        return static_cast<unsigned int>(impl_->optimizerParams.maxSteps);
    }
    void FRTree::setGoalTolerance(double tolerance)
    {
        requirePositive(tolerance, "goal_tolerance");
        impl_->goalTolerance = tolerance;
    }
    double FRTree::getGoalTolerance() const
    {
        return impl_->goalTolerance;
    }
    void FRTree::setSafetyMargin(double margin)
    {
        if (!(margin >= 0.0) || !std::isfinite(margin))
            throw ompl::Exception("FRTree", "parameter safety_margin must be a non-negative number");
        impl_->optimizerParams.margin = margin;
    }
    double FRTree::getSafetyMargin() const
    {
        return impl_->optimizerParams.margin;
    }
    void FRTree::setSampledDirections(unsigned int count)
    {
        if (count > 3600)
            throw ompl::Exception("FRTree", "parameter sampled_directions must be at most 3600");
        impl_->directionParams.sampledDirections = count;
    }
    unsigned int FRTree::getSampledDirections() const
    {
        return impl_->directionParams.sampledDirections;
    }
    void FRTree::setMaxReplans(unsigned int replans)
    {
        impl_->maxReplans = std::max(1u, replans);
    }
    unsigned int FRTree::getMaxReplans() const
    {
        return impl_->maxReplans;
    }

    const std::vector<Pose2> &FRTree::getExecutedPath() const
    {
        return impl_->path;
    }
    const FreeRegionTree &FRTree::getTree() const
    {
        if (!impl_->tree)
            throw ompl::Exception("FRTree", "no tree: solve() has not run");
        return *impl_->tree;
    }
    const std::vector<ReplanRecord> &FRTree::getReplanHistory() const
    {
        return impl_->history;
    }
    const NavigationStats &FRTree::getStats() const
    {
        return impl_->stats;
    }

    void FRTree::clear()
    {
        Planner::clear();
        freeDataStates();
        impl_->tree.reset();
        impl_->path.clear();
        impl_->history.clear();
        impl_->anchors.clear();
        impl_->passages.clear();
        impl_->stats = NavigationStats();
        impl_->velocity.setZero();
        progressReplans_ = 0;
        progressNodes_ = 0;
    }

    void FRTree::setup()
    {
        Planner::setup();
        if (!std::dynamic_pointer_cast<ob::SE2StateSpace>(si_->getStateSpace()))
        {
            OMPL_ERROR("%s: the state space must be an ompl::base::SE2StateSpace", getName().c_str());
            setup_ = false;
        }
    }

    ob::PlannerStatus FRTree::solve(const ob::PlannerTerminationCondition &ptc)
    {
        if (!std::dynamic_pointer_cast<ob::SE2StateSpace>(si_->getStateSpace()))
        {
            OMPL_ERROR("%s: the state space must be an ompl::base::SE2StateSpace", getName().c_str());
            return ob::PlannerStatus::ABORT;
        }
        if (!sensor_)
        {
            OMPL_ERROR("%s: no sensor: call setSensor() before solve()", getName().c_str());
            return ob::PlannerStatus::ABORT;
        }
        try
        {
            checkValidity();
        }
        catch (const ompl::Exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            return ob::PlannerStatus::INVALID_START;
        }
        const ob::State *startState = pis_.nextStart();
        if (!startState)
        {
            OMPL_ERROR("%s: no valid start state", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        auto goalRegion = std::dynamic_pointer_cast<ob::GoalSampleableRegion>(pdef_->getGoal());
        if (!goalRegion || !goalRegion->canSample())
        {
            OMPL_ERROR("%s: the goal must have a position (a GoalSampleableRegion such as GoalState)",
                       getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        ob::State *goalState = si_->allocState();
        goalRegion->sampleGoal(goalState);
        const Pose2 goalPose = stateToPose(goalState);
        const bool goalInBounds = si_->satisfiesBounds(goalState);
        si_->freeState(goalState);
        if (!goalInBounds || !goalPose.isFinite())
        {
            OMPL_ERROR("%s: the goal (%g, %g) is outside the state space bounds", getName().c_str(), goalPose.x,
                       goalPose.y);
            return ob::PlannerStatus::INVALID_GOAL;
        }

        clear();
        sensor_->reset();
        const Pose2 start = stateToPose(startState);
        const Eigen::Vector2d goal = goalPose.position();
        Impl::Outcome outcome;
        try
        {
            outcome = impl_->navigate(*sensor_, start, goal, ptc, progressReplans_, progressNodes_);
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            return ob::PlannerStatus::CRASH;
        }
        NavigationStats &stats = impl_->stats;
        stats.reached = outcome == Impl::Outcome::Reached;
        stats.exhausted = outcome == Impl::Outcome::Exhausted;
        stats.treeNodes = static_cast<int>(impl_->tree->size());
        stats.deadNodes =
            static_cast<int>(std::count_if(impl_->tree->nodes().begin(), impl_->tree->nodes().end(),
                                           [](const TreeNode &n) { return n.status == NodeStatus::Dead; }));
        progressNodes_ = stats.treeNodes;

        if (stats.exhausted)
        {
            OMPL_INFORM("%s: the goal is unreachable from what was seen (tree exhausted after %d replans)",
                        getName().c_str(), stats.replans);
            return ob::PlannerStatus::ABORT;
        }
        auto path = std::make_shared<og::PathGeometric>(si_);
        appendPoses(impl_->path, *path);
        const double distance = (impl_->pose.position() - goal).norm();
        pdef_->addSolutionPath(path, !stats.reached, stats.reached ? 0.0 : distance, getName());
        OMPL_INFORM("%s: %s after %d replans, %zu tree nodes", getName().c_str(),
                    stats.reached ? "reached the goal" : "stopped before the goal", stats.replans, impl_->tree->size());
        return stats.reached ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
    }

    void FRTree::getPlannerData(ob::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        const NavigationStats &stats = impl_->stats;
        data.properties["replans INTEGER"] = std::to_string(stats.replans);
        data.properties["tree nodes INTEGER"] = std::to_string(stats.treeNodes);
        data.properties["dead nodes INTEGER"] = std::to_string(stats.deadNodes);
        data.properties["optimization failures INTEGER"] = std::to_string(stats.optimizationFailures);
        data.properties["tree construction time REAL"] = std::to_string(median(stats.treeConstructionMs));
        data.properties["goal selection time REAL"] = std::to_string(median(stats.goalSelectionMs));
        data.properties["trajectory optimization time REAL"] = std::to_string(median(stats.trajectoryOptimizationMs));
        data.properties["replanning cycle time REAL"] = std::to_string(median(stats.cycleMs));
        if (!impl_->tree)
            return;
        // Vertices: the replan points of the nodes that were kept (tag = NodeStatus); edges: tree edges.
        // PlannerData keeps pointers to the states, so the planner owns them until the next clear().
        std::vector<unsigned int> index(impl_->tree->size(), ob::PlannerData::INVALID_INDEX);
        for (const TreeNode &n : impl_->tree->nodes())
        {
            if (n.status == NodeStatus::Pruned)
                continue;
            ob::State *s = si_->allocState();
            impl_->dataStates.push_back(s);
            poseToState(Pose2(n.replanPoint, n.isRoot() ? 0.0 : n.direction.angle), s);
            ob::PlannerDataVertex vertex(s, static_cast<int>(n.status));
            index[n.id] = n.isRoot() ? data.addStartVertex(vertex) : data.addVertex(vertex);
            if (!n.isRoot() && index[n.parent] != ob::PlannerData::INVALID_INDEX)
                data.addEdge(index[n.parent], index[n.id], ob::PlannerDataEdge(), ob::Cost(n.edgeLength));
        }
    }

    void FRTree::freeDataStates()
    {
        for (ob::State *s : impl_->dataStates)
            si_->freeState(s);
        impl_->dataStates.clear();
    }
}  // namespace ompl_frtree
