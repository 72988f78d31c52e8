#include "ompl_frtree/render/SceneFromRun.h"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "ompl_frtree/tree/FreeRegionTree.h"

namespace ompl_frtree
{
    namespace
    {
        /** \brief Relative slack below the perception range at which a beam end counts as a no-return. */
        constexpr double missTolerance = 1e-9;

        RenderNodeStatus renderStatus(NodeStatus status)
        {
            switch (status)
            {
                case NodeStatus::Visited:
                    return RenderNodeStatus::Visited;
                case NodeStatus::Dead:
                    return RenderNodeStatus::Dead;
                case NodeStatus::Pruned:
                    return RenderNodeStatus::Pruned;
                case NodeStatus::Open:
                    break;
            }
            return RenderNodeStatus::Open;
        }

        /** \brief The first \e count nodes of \e tree with \e statuses (the tree's own when empty), and the
            free regions of the nodes that were not pruned. */
        void addTree(RenderScene &scene, const FreeRegionTree &tree, std::size_t count,
                     const std::vector<int> &statuses)
        {
            count = std::min(count, tree.size());
            for (NodeId id = 0; id < count; ++id)
            {
                const TreeNode &n = tree.node(id);
                RenderNode node;
                node.point = n.replanPoint;
                node.parent = n.isRoot() ? -1 : static_cast<int>(n.parent);
                node.status = renderStatus(id < statuses.size() ? static_cast<NodeStatus>(statuses[id]) : n.status);
                node.edge = n.edge;
                scene.nodes.push_back(node);
                if (node.status == RenderNodeStatus::Pruned)
                    continue;
                for (const ConvexPolygon &region : n.sequence.regions)
                    if (!region.isEmpty())
                        scene.regions.push_back(region);
            }
        }

        /** \brief A scan seen from \e sensor: end points nearer than \e range are hits, the others no-returns. */
        RenderScan renderScan(const Pose2 &sensor, const std::vector<Eigen::Vector2d> &points, double range)
        {
            RenderScan scan;
            scan.origin = sensor.position();
            for (const Eigen::Vector2d &q : points)
            {
                const bool miss = (q - scan.origin).norm() >= range * (1.0 - missTolerance);
                (miss ? scan.misses : scan.points).push_back(q);
            }
            return scan;
        }

        /** \brief A replanning's scans: the first one and those taken after turning to look around. */
        void addScans(RenderScene &scene, const ReplanRecord &record, double range)
        {
            scene.scans.push_back(renderScan(record.sensorPose, record.scanPoints, range));
            for (const LookRecord &look : record.looks)
                scene.scans.push_back(renderScan(look.sensorPose, look.scanPoints, range));
        }

        double pathLength(const std::vector<Pose2> &path)
        {
            double length = 0.0;
            for (std::size_t i = 1; i < path.size(); ++i)
                length += (path[i].position() - path[i - 1].position()).norm();
            return length;
        }

        /** \brief Text lines: replannings shown, node counts by status (the tree's count leaves out pruned
            children), path length. */
        std::vector<std::string> notes(const RenderScene &scene, std::size_t replans)
        {
            std::size_t open = 0, visited = 0, dead = 0, pruned = 0;
            for (const RenderNode &n : scene.nodes)
            {
                open += n.status == RenderNodeStatus::Open;
                visited += n.status == RenderNodeStatus::Visited;
                dead += n.status == RenderNodeStatus::Dead;
                pruned += n.status == RenderNodeStatus::Pruned;
            }
            std::ostringstream length;
            length << std::fixed << std::setprecision(1) << pathLength(scene.path) << " m";
            return {"replannings: " + std::to_string(replans),
                    "tree: " + std::to_string(open + visited + dead) + " nodes (" + std::to_string(pruned) + " pruned)",
                    "  " + std::to_string(open) + " open, " + std::to_string(visited) + " visited, " +
                        std::to_string(dead) + " dead",
                    "path length: " + length.str()};
        }
    }  // namespace

    std::vector<double> speedsAlong(const std::vector<TimedState> &timedPath)
    {
        std::vector<double> speeds;
        for (std::size_t i = 1; i < timedPath.size(); ++i)
        {
            const Pose2 &a = timedPath[i - 1].pose, &b = timedPath[i].pose;
            if (a == b)
                continue;  // waiting: the geometric path holds the pose once (FRTree::Impl::appendState)
            const double distance = (b.position() - a.position()).norm();
            const double dt = timedPath[i].time - timedPath[i - 1].time;
            speeds.push_back(dt > 0.0 ? distance / dt : 0.0);
        }
        return speeds;
    }

    RenderScene sceneFromRun(const Scenario &scenario, const FRTree &planner, std::size_t uptoReplan)
    {
        const std::vector<ReplanRecord> &history = planner.getReplanHistory();
        const FreeRegionTree &tree = planner.getTree();
        const bool whole = uptoReplan == WHOLE_RUN;
        if (!whole && uptoReplan >= history.size())
            throw std::out_of_range("sceneFromRun: uptoReplan = " + std::to_string(uptoReplan) + " but the run has " +
                                    std::to_string(history.size()) + " replannings");
        const std::size_t last = whole ? history.size() : uptoReplan + 1;  // records shown: [0, last)
        const double range = std::min(scenario.sensor.range, planner.getSensorRange());
        const std::vector<Pose2> &path = planner.getExecutedPath();

        RenderScene scene;
        scene.scenario = &scenario;
        if (whole)
        {
            addTree(scene, tree, tree.size(), {});
            scene.path = path;
        }
        else
        {
            const ReplanRecord &r = history[uptoReplan];
            addTree(scene, tree, r.treeSize, r.nodeStatus);
            scene.path.assign(path.begin(),
                              path.begin() + static_cast<std::ptrdiff_t>(std::min(r.pathEnd, path.size())));
            scene.corridor = r.corridor;
            scene.robot = r.pose;
            scene.title = scenario.name + ": replanning " + std::to_string(uptoReplan + 1) + " of " +
                          std::to_string(history.size());
        }
        std::vector<double> speeds = speedsAlong(planner.getTimedPath());
        if (speeds.size() + 1 == path.size() && !scene.path.empty())
        {
            speeds.resize(scene.path.size() - 1);
            scene.pathSpeeds = std::move(speeds);
        }
        for (std::size_t k = 0; k < last; ++k)
        {
            if (whole || k == uptoReplan)
                addScans(scene, history[k], range);
            if (history[k].chosenNode >= 0)
                scene.intermediateGoals.push_back(history[k].intermediateGoal);
        }
        scene.notes = notes(scene, last);
        return scene;
    }

    std::vector<RenderScene> framesFromRun(const Scenario &scenario, const FRTree &planner)
    {
        std::vector<RenderScene> frames;
        for (std::size_t k = 0; k < planner.getReplanHistory().size(); ++k)
            frames.push_back(sceneFromRun(scenario, planner, k));
        return frames;
    }
}  // namespace ompl_frtree
