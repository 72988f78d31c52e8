#ifndef OMPL_FRTREE_RENDER_RENDER_SCENE_
#define OMPL_FRTREE_RENDER_RENDER_SCENE_

#include <optional>
#include <string>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Pose2.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    /** \brief The status of a FreeRegionTree node as drawn (mirrors the tree's own status). */
    enum class RenderNodeStatus
    {
        Open,     ///< a candidate not yet driven to
        Visited,  ///< the robot reached its replan point
        Dead,     ///< found impassable (optimization failed) or a dead end
        Pruned    ///< removed by pruning; drawn only with RenderOptions::drawPruned
    };

    /** \brief One tree node to draw: its replan point, its parent and the edge that leads to it. */
    struct RenderNode
    {
        /** \brief The node's replan point (world frame). */
        Eigen::Vector2d point{0.0, 0.0};
        /** \brief Index of the parent in RenderScene::nodes; -1 for the root. */
        int parent{-1};
        /** \brief Drawn colour and marker. */
        RenderNodeStatus status{RenderNodeStatus::Open};
        /** \brief Polyline from the parent's replan point to this node's (world frame); empty: a straight line. */
        std::vector<Eigen::Vector2d> edge;
    };

    /** \brief The points of one scan and where it was taken from (for the optional rays). */
    struct RenderScan
    {
        /** \brief Sensor position (world frame). */
        Eigen::Vector2d origin{0.0, 0.0};
        /** \brief End points of the beams that hit something (world frame), drawn as dots. */
        std::vector<Eigen::Vector2d> points;
        /** \brief End points of the beams without a return (at the range limit): only their rays are drawn. */
        std::vector<Eigen::Vector2d> misses;
    };

    /** \brief Everything one picture shows, as plain data, independent of the planner (an adapter such as
        sceneFromRun fills it from a run). Only \e scenario is required; every other field may be empty. */
    struct RenderScene
    {
        /** \brief World (bounds, obstacles, grid), robot footprint, start, goal and goal tolerance. Not owned;
            must outlive the rendering call. */
        const Scenario *scenario{nullptr};
        /** \brief Heading of the picture; empty: the scenario's name. */
        std::string title;
        /** \brief The executed trajectory, drawn as a polyline with the footprint at intervals. */
        std::vector<Pose2> path;
        /** \brief The robot's speed (m/s) along each step of \e path (path.size() - 1 values, e.g. from a timed path,
            see speedsAlong): when given, the path is coloured by speed from blue (at rest) to red (the robot's
            maximum speed) and the legend names the scale; otherwise it is drawn in the path colour. */
        std::vector<double> pathSpeeds;
        /** \brief Free regions of the tree, drawn translucent. */
        std::vector<ConvexPolygon> regions;
        /** \brief The corridor the current trajectory was optimized in, highlighted above the regions. */
        std::vector<ConvexPolygon> corridor;
        /** \brief Tree nodes (replan points) and edges, coloured by status. */
        std::vector<RenderNode> nodes;
        /** \brief Scans: their points (and optionally their rays). */
        std::vector<RenderScan> scans;
        /** \brief Intermediate goals chosen along the run. */
        std::vector<Eigen::Vector2d> intermediateGoals;
        /** \brief The robot's current pose (a frame of a step-by-step view): footprint filled, sensor range
            circle. */
        std::optional<Pose2> robot;
        /** \brief Extra text lines printed under the legend (e.g. replans, path length). */
        std::vector<std::string> notes;
    };
}  // namespace ompl_frtree

#endif
