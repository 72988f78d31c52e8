#include "ompl_frtree/tree/DynamicTreeUpdate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ompl_frtree/perception/ScanTopology.h"
#include "ompl_frtree/tree/NarrowPassage.h"

namespace ompl_frtree
{
    namespace
    {
        // The regions of a child and their consecutive intersections: Q_A, Q_A ∩ Q_B, Q_B, Q_B ∩ Q_C, Q_C.
        std::array<const ConvexPolygon *, 5> regionsAndIntersections(const TreeNode &child)
        {
            const auto &q = child.sequence.regions;
            return {&q[0], &child.intersections[0], &q[1], &child.intersections[1], &q[2]};
        }

        // The way from the scan's position as far as the scan sees it free (sampled every 5 cm along each leg).
        std::vector<Eigen::Vector2d> seenPart(const std::vector<Eigen::Vector2d> &way, const Scan &scan,
                                              const ScanTopology &topology)
        {
            constexpr double kStep = 0.05;
            const Eigen::Vector2d origin = scan.pose.position();
            const auto seen = [&](const Eigen::Vector2d &p)
            {
                const Eigen::Vector2d r = p - origin;
                return r.norm() <= topology.freeRange(std::atan2(r.y(), r.x()), 0.0);
            };
            std::vector<Eigen::Vector2d> part{origin};
            for (std::size_t k = 1; k < way.size(); ++k)
            {
                const Eigen::Vector2d a = part.back(), b = way[k];
                const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kStep)));
                int s = 0;
                while (s < steps && seen(a + (b - a) * (static_cast<double>(s + 1) / steps)))
                    ++s;
                if (s > 0)
                    part.push_back(a + (b - a) * (static_cast<double>(s) / steps));
                if (s < steps)
                    break;
            }
            return part;
        }

        // RegionSequence::isValid() on the intersections the node already holds (saves recomputing them).
        bool hasValidRegions(const TreeNode &child)
        {
            for (const ConvexPolygon *set : regionsAndIntersections(child))
                if (set->isEmpty())
                    return false;
            return std::isfinite(child.direction.angle) && child.replanPoint.allFinite();
        }

        // Siblings are merged in this order of preference: the goal direction, then the longer free length.
        bool preferred(const TreeNode &a, const TreeNode &b)
        {
            const bool aGoal = a.direction.rule == DirectionRule::Goal;
            const bool bGoal = b.direction.rule == DirectionRule::Goal;
            if (aGoal != bGoal)
                return aGoal;
            if (a.direction.freeLength != b.direction.freeLength)
                return a.direction.freeLength > b.direction.freeLength;
            return a.id < b.id;
        }
    }  // namespace

    std::vector<NodeId> PruneReport::kept() const
    {
        std::vector<NodeId> ids;
        for (const ChildVerdict &v : verdicts)
            if (v.reason == PruneReason::None)
                ids.push_back(v.node);
        return ids;
    }

    DynamicTreeUpdate::DynamicTreeUpdate(const Footprint &footprint, const TreeParams &params,
                                         const FeaturePointParams &featureParams,
                                         const DirectionParams &directionParams,
                                         const RegionSequenceParams &sequenceParams)
        : footprint_(footprint),
          params_(params),
          featureExtractor_(featureParams),
          directionExtractor_(directionParams),
          sequenceBuilder_(sequenceParams)
    {
        params_.validate();
    }

    std::optional<double> DynamicTreeUpdate::travelDirection(const FreeRegionTree &tree, NodeId nodeId)
    {
        const TreeNode &n = tree.node(nodeId);
        if (n.isRoot())
            return std::nullopt;
        return n.direction.angle;
    }

    ExpansionReport DynamicTreeUpdate::expand(FreeRegionTree &tree, NodeId nodeId, const Scan &scan,
                                              const std::optional<Eigen::Vector2d> &goal,
                                              const ExpansionView &view) const
    {
        {
            // A reference into the tree would dangle once children are added: check, then let it go.
            const TreeNode &n = tree.node(nodeId);
            if (n.expanded)
                throw std::logic_error("DynamicTreeUpdate::expand: node " + std::to_string(nodeId) +
                                       " was already expanded");
            if (n.status != NodeStatus::Visited)
                throw std::logic_error("DynamicTreeUpdate::expand: node " + std::to_string(nodeId) + " is " +
                                       toString(n.status) + ", not visited");
        }
        return expandView(tree, nodeId, scan, goal, view);
    }

    ExpansionReport DynamicTreeUpdate::addView(FreeRegionTree &tree, NodeId nodeId, const Scan &scan,
                                               const std::optional<Eigen::Vector2d> &goal,
                                               const ExpansionView &view) const
    {
        {
            const TreeNode &n = tree.node(nodeId);
            if (!n.expanded || n.status != NodeStatus::Visited)
                throw std::logic_error("DynamicTreeUpdate::addView: node " + std::to_string(nodeId) + " is " +
                                       (n.expanded ? toString(n.status) : "not expanded") +
                                       ", not an expanded visited node");
        }
        return expandView(tree, nodeId, scan, goal, view);
    }

    ExpansionReport DynamicTreeUpdate::expandView(FreeRegionTree &tree, NodeId nodeId, const Scan &scan,
                                                  const std::optional<Eigen::Vector2d> &goal,
                                                  const ExpansionView &view) const
    {
        ExpansionReport report;
        report.featurePoints = featureExtractor_.extract(scan);
        report.directions = directionExtractor_.extract(scan, report.featurePoints, goal);
        const std::vector<Eigen::Vector2d> computed =
            view.boundary ? std::vector<Eigen::Vector2d>()
                          : visibleBoundaryPoints(scan, params_.boundarySpacing, ConvexPolygon(), params_.beamGapShare);
        const std::vector<Eigen::Vector2d> &obstacles = view.boundary ? *view.boundary : computed;
        if (nodeId == tree.root() && !tree.node(nodeId).expanded)
            tree.addVisitedRegion(sequenceBuilder_.decomposition().seed(tree.node(nodeId).replanPoint, obstacles,
                                                                        params_.visitedSeedHalfSize));
        // The rules' directions first; the sampled ones (their regions built only then) if nothing of those
        // survives, nor any child of an earlier view.
        std::array<std::vector<InterestingDirection>, 2> stages;
        for (const InterestingDirection &d : report.directions)
            stages[d.rule == DirectionRule::Sampled ? 1 : 0].push_back(d);
        const std::optional<double> travel = travelDirection(tree, nodeId);
        for (std::size_t stage = 0; stage < stages.size(); ++stage)
        {
            if (stage > 0 && (stages[stage].empty() || isAlive(tree, nodeId, false)))
                break;
            std::vector<NodeId> ids;
            std::optional<GuideChild> guide;
            if (stage == 0)
            {
                const std::size_t first = tree.size();
                guide = addGuides(tree, nodeId, scan, view, obstacles, travel, report.prune.verdicts);
                for (NodeId id = first; id < tree.size(); ++id)
                    report.children.push_back(id);
                if (guide)
                    ids.push_back(guide->node);
            }
            std::vector<DirectedSequence> material;
            material.reserve(stages[stage].size());
            for (const InterestingDirection &d : stages[stage])
                material.emplace_back(d,
                                      sequenceBuilder_.build(scan.pose.position(), d.angle, d.freeLength, obstacles));
            const std::vector<NodeId> rules = addChildren(tree, nodeId, material);
            report.children.insert(report.children.end(), rules.begin(), rules.end());
            ids.insert(ids.end(), rules.begin(), rules.end());
            const bool final = view.final && (stage + 1 == stages.size() || stages[stage + 1].empty());
            const PruneReport part = pruneOpen(tree, nodeId, travel, obstacles, final, ids, guide);
            report.prune.verdicts.insert(report.prune.verdicts.end(), part.verdicts.begin(), part.verdicts.end());
            report.prune.nodeDead = part.nodeDead;
        }
        return report;
    }

    bool DynamicTreeUpdate::isAlive(const FreeRegionTree &tree, NodeId nodeId, bool countGuide)
    {
        const TreeNode &n = tree.node(nodeId);
        return std::any_of(n.children.begin(), n.children.end(),
                           [&tree, countGuide](NodeId c)
                           {
                               const TreeNode &child = tree.node(c);
                               return (child.status == NodeStatus::Open || child.status == NodeStatus::Visited) &&
                                      (countGuide || child.direction.rule != DirectionRule::Guide);
                           });
    }

    void DynamicTreeUpdate::addGuide(std::vector<DirectedSequence> &material, const Scan &scan,
                                     const std::vector<Eigen::Vector2d> &way,
                                     const std::vector<Eigen::Vector2d> &obstacles) const
    {
        constexpr double kShortest = 0.6;
        if (way.size() < 2)
            return;
        const std::vector<Eigen::Vector2d> part =
            seenPart(way, scan, ScanTopology(scan, directionExtractor_.params().discontinuity));
        double length = 0.0;
        for (std::size_t k = 1; k < part.size(); ++k)
            length += (part[k] - part[k - 1]).norm();
        if (length < kShortest)
            return;
        const Eigen::Vector2d u = part[1] - part[0];
        material.emplace_back(InterestingDirection{std::atan2(u.y(), u.x()), length, DirectionRule::Guide},
                              sequenceBuilder_.buildAlong(part, obstacles));
    }

    std::optional<DynamicTreeUpdate::GuideChild> DynamicTreeUpdate::addGuides(
        FreeRegionTree &tree, NodeId nodeId, const Scan &scan, const ExpansionView &view,
        const std::vector<Eigen::Vector2d> &obstacles, std::optional<double> travel,
        std::vector<ChildVerdict> &verdicts) const
    {
        std::vector<Eigen::Vector2d> way = view.guideWay;
        for (int k = 0; k < params_.maxGuides; ++k)
        {
            std::vector<DirectedSequence> material;
            addGuide(material, scan, way, obstacles);
            if (material.empty())
                return std::nullopt;
            const NodeId id = addChildren(tree, nodeId, material).front();
            if (!view.nextGuideWay || k + 1 == params_.maxGuides)
                return GuideChild{id, std::nullopt};
            const PruneReason reason = check(tree, tree.node(id), travel);
            if (!testsTheFootprint(reason))
                return GuideChild{id, reason};
            tree.markPruned(id, reason);
            verdicts.push_back({id, reason});
            way = view.nextGuideWay(tree.node(id), reason);
        }
        return std::nullopt;
    }

    bool DynamicTreeUpdate::settle(FreeRegionTree &tree, NodeId nodeId,
                                   const std::vector<Eigen::Vector2d> &obstacles) const
    {
        if (isAlive(tree, nodeId))
            return false;
        const TreeNode &n = tree.node(nodeId);
        if (n.status != NodeStatus::Dead)
            tree.markDead(nodeId,
                          sequenceBuilder_.decomposition().seed(n.replanPoint, obstacles, params_.deadSeedHalfSize));
        return true;
    }

    std::vector<NodeId> DynamicTreeUpdate::addChildren(FreeRegionTree &tree, NodeId nodeId,
                                                       const std::vector<DirectedSequence> &children) const
    {
        tree.node(nodeId);  // range check even when there is no child to add
        std::vector<NodeId> ids;
        ids.reserve(children.size());
        for (const DirectedSequence &child : children)
            ids.push_back(tree.addChild(nodeId, child.first, child.second));
        return ids;
    }

    PruneReason DynamicTreeUpdate::checkGeometry(const TreeNode &child) const
    {
        // The sets the footprint must fit in (see TreeParams::pruneByFurthestIntersection and onlyTheDrive).
        const auto sets = regionsAndIntersections(child);
        const bool onlyTheDrive =
            (params_.onlyTheDrive || child.direction.rule == DirectionRule::Guide) && traversable_;
        const auto mustHoldRobot = [&](const ConvexPolygon *set)
        {
            if (onlyTheDrive)
                return set == &child.sequence.regions[0] || set == &child.sequence.regions[1];
            return set != &child.intersections[1] || params_.pruneByFurthestIntersection;
        };
        const double minArea = params_.areaSafetyFactor * footprint_.area();
        for (const ConvexPolygon *set : sets)
            if (mustHoldRobot(set) && set->area() < minArea)
                return PruneReason::Area;
        const double requiredWidth = footprint_.minimumWidth() + params_.passageClearance;
        const auto &q = child.sequence.regions;
        for (std::size_t i = 0; i < 2 && !onlyTheDrive; ++i)
            if (narrowPassageWidth(q[i], q[i + 1], child.intersections[i], params_.boundaryTolerance) < requiredWidth)
                return PruneReason::NarrowPassage;
        if (params_.pruneByRegionWidth)
            for (const ConvexPolygon *set : sets)
                if (mustHoldRobot(set) && set->minimumWidth() < requiredWidth)
                    return PruneReason::RegionWidth;
        return PruneReason::None;
    }

    PruneReason DynamicTreeUpdate::check(const FreeRegionTree &tree, const TreeNode &child,
                                         std::optional<double> travelDirection) const
    {
        if (!hasValidRegions(child))
            return PruneReason::InvalidSequence;
        if (travelDirection &&
            std::abs(angleDifference(child.direction.angle, *travelDirection)) > params_.backwardAngle)
            return PruneReason::BackwardAngle;
        if (tree.inHistory(params_.historyAtFurthestRegion ? child.furthestPoint() : child.replanPoint))
            return PruneReason::History;
        const PruneReason geometry = checkGeometry(child);
        if (geometry == PruneReason::None && traversable_ && !traversable_(tree, child.id))
            return PruneReason::HandOver;
        return geometry;
    }

    bool DynamicTreeUpdate::prunedByHeuristic(const FreeRegionTree &tree, NodeId id)
    {
        const TreeNode &n = tree.node(id);
        const bool heuristic =
            n.pruneReason == PruneReason::BackwardAngle || n.pruneReason == PruneReason::MergedWithSibling;
        return n.status == NodeStatus::Pruned && heuristic && !n.isRoot() && tree.node(n.parent).expanded;
    }

    std::vector<NodeId> DynamicTreeUpdate::reconsiderPruned(FreeRegionTree &tree) const
    {
        std::vector<NodeId> reopened;
        for (const TreeNode &n : tree.nodes())
            if (prunedByHeuristic(tree, n.id) && check(tree, n, std::nullopt) == PruneReason::None)
                reopened.push_back(n.id);
        for (NodeId id : reopened)
            tree.reopen(id);
        return reopened;
    }

    bool DynamicTreeUpdate::reconsiderChild(FreeRegionTree &tree, NodeId id) const
    {
        if (!prunedByHeuristic(tree, id) || check(tree, tree.node(id), std::nullopt) != PruneReason::None)
            return false;
        tree.reopen(id);
        return true;
    }

    void DynamicTreeUpdate::mergeSiblings(const FreeRegionTree &tree, std::vector<ChildVerdict> &verdicts,
                                          std::vector<double> keptAngles) const
    {
        // The guide's child neither merges nor absorbs: its angle is only its way's first leg, and the way may
        // bend where a rule's child goes straight on.
        std::vector<ChildVerdict *> survivors;
        for (ChildVerdict &v : verdicts)
            if (v.reason == PruneReason::None && tree.node(v.node).direction.rule != DirectionRule::Guide)
                survivors.push_back(&v);
        std::sort(survivors.begin(), survivors.end(),
                  [&tree](const ChildVerdict *a, const ChildVerdict *b)
                  { return preferred(tree.node(a->node), tree.node(b->node)); });
        for (ChildVerdict *v : survivors)
        {
            const double angle = tree.node(v->node).direction.angle;
            const bool duplicate = std::any_of(
                keptAngles.begin(), keptAngles.end(),
                [&](double kept) { return std::abs(angleDifference(angle, kept)) < params_.siblingMergeAngle; });
            if (duplicate)
                v->reason = PruneReason::MergedWithSibling;
            else
                keptAngles.push_back(angle);
        }
    }

    PruneReport DynamicTreeUpdate::prune(FreeRegionTree &tree, NodeId nodeId, std::optional<double> travelDirection,
                                         const std::vector<Eigen::Vector2d> &obstacles) const
    {
        std::vector<NodeId> open;
        for (NodeId c : tree.node(nodeId).children)
            if (tree.node(c).status == NodeStatus::Open)
                open.push_back(c);
        return pruneOpen(tree, nodeId, travelDirection, obstacles, true, open);
    }

    PruneReport DynamicTreeUpdate::pruneOpen(FreeRegionTree &tree, NodeId nodeId, std::optional<double> travelDirection,
                                             const std::vector<Eigen::Vector2d> &obstacles, bool final,
                                             const std::vector<NodeId> &candidates,
                                             const std::optional<GuideChild> &judged) const
    {
        // The candidates are judged; the node's other open children (an earlier view's) stay as they are, and a
        // candidate pointing where one of them points merges into it.
        PruneReport report;
        std::vector<double> keptAngles;
        for (NodeId c : tree.node(nodeId).children)
        {
            if (tree.node(c).status != NodeStatus::Open)
                continue;
            if (judged && judged->node == c && judged->reason)
                report.verdicts.push_back({c, *judged->reason});
            else if (std::find(candidates.begin(), candidates.end(), c) != candidates.end())
                report.verdicts.push_back({c, check(tree, tree.node(c), travelDirection)});
            else
                keptAngles.push_back(tree.node(c).direction.angle);
        }
        mergeSiblings(tree, report.verdicts, std::move(keptAngles));
        for (const ChildVerdict &v : report.verdicts)
            if (v.reason != PruneReason::None)
                tree.markPruned(v.node, v.reason);
        tree.markExpanded(nodeId);
        report.nodeDead = final && settle(tree, nodeId, obstacles);
        return report;
    }
}  // namespace ompl_frtree
