#ifndef OMPL_FRTREE_RENDER_SCENE_FROM_RUN_
#define OMPL_FRTREE_RENDER_SCENE_FROM_RUN_

#include <cstddef>
#include <limits>
#include <vector>

#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/render/RenderScene.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    /** \brief The uptoReplan value of sceneFromRun that shows the whole run. */
    constexpr std::size_t WHOLE_RUN = std::numeric_limits<std::size_t>::max();

    /** \brief The picture of the last solve of \e planner on \e scenario (which must outlive the scene).
        With \e uptoReplan = WHOLE_RUN: the final tree (nodes, edges, every node's free regions), the whole
        executed path, every scan and every intermediate goal. With a replanning index k: the tree as it was
        after replanning k (ReplanRecord::treeSize nodes with their statuses then), the path up to
        ReplanRecord::pathEnd, the scan of replanning k with the robot at the pose it was taken from, its
        corridor, and the intermediate goals chosen so far. Beams ending at the perception range (the smaller
        of the scenario's sensor range and the planner's) count as no-returns: their end points are not drawn
        as dots. The path is coloured by speed (RenderScene::pathSpeeds, from FRTree::getTimedPath). Throws
       std::out_of_range naming \e uptoReplan when it is neither WHOLE_RUN nor the index of a replanning, and
       ompl::Exception when the planner has not solved. */
    RenderScene sceneFromRun(const Scenario &scenario, const FRTree &planner, std::size_t uptoReplan = WHOLE_RUN);

    /** \brief The speed (m/s) of each step between the distinct poses of \e timedPath: the steps of the geometric
        path it was driven along (FRTree::getExecutedPath holds each pose once; a wait adds time, not a pose). */
    std::vector<double> speedsAlong(const std::vector<TimedState> &timedPath);

    /** \brief One scene per replanning of the last solve, for a step-by-step view: sceneFromRun(scenario,
        planner, k) for every k. */
    std::vector<RenderScene> framesFromRun(const Scenario &scenario, const FRTree &planner);
}  // namespace ompl_frtree

#endif
