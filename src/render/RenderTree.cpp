// The renderer's drawing of the free regions and the tree: translucent regions, the tree's edges and nodes by status
// (see Renderer.cpp for the scene and the files).
#include "RenderDetail.h"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace ompl_frtree
{
    namespace render_detail
    {
        // ---------------------------------------------------------------- the free regions

        void drawRegions(const Painter &p, const std::vector<ConvexPolygon> &regions, const RenderColour &fill,
                         const RenderColour &outline)
        {
            // Overlapping regions would add up to an opaque blot: draw them opaque in a group and paint the group
            // translucent, so the union has one tint and every outline shows once.
            const auto layer = [&](const RenderColour &colour, bool outlines)
            {
                cairo_push_group(p.cr);
                RenderColour opaque = colour;
                opaque.a = 1.0;
                for (const ConvexPolygon &region : regions)
                {
                    cairo_new_path(p.cr);
                    tracePoints(p, region.vertices(), true);
                    if (outlines)
                        stroke(p, opaque, p.options.outlineWidth, false);
                    else
                        fillStroke(p.cr, opaque, opaque, 0.0);
                }
                cairo_pop_group_to_source(p.cr);
                cairo_paint_with_alpha(p.cr, colour.a);
            };
            if (regions.empty())
                return;
            layer(fill, false);
            layer(outline, true);
        }

        // ---------------------------------------------------------------- the tree

        EdgeStyle edgeStyle(const RenderOptions &o, RenderNodeStatus status)
        {
            const bool pruned = status == RenderNodeStatus::Pruned;
            return {statusColour(o.palette, status), pruned ? o.outlineWidth : o.edgeWidth,
                    status == RenderNodeStatus::Dead || pruned};
        }

        double nodeRadius(const RenderOptions &o, RenderNodeStatus status)
        {
            return (status == RenderNodeStatus::Pruned ? prunedScale : 1.0) * o.nodeRadius;
        }

        void drawEdge(const Painter &p, const std::vector<RenderNode> &nodes, const RenderNode &node)
        {
            cairo_new_path(p.cr);
            if (node.edge.empty())
            {
                moveTo(p, nodes[node.parent].point);
                lineTo(p, node.point);
            }
            else
                tracePoints(p, node.edge, false);
            const EdgeStyle style = edgeStyle(p.options, node.status);
            stroke(p, style.colour, style.width, style.dashed);
        }

        bool shown(const Painter &p, const RenderNode &node)
        {
            return node.status != RenderNodeStatus::Pruned || p.options.drawPruned;
        }

        void drawTreeEdges(const Painter &p, const std::vector<RenderNode> &nodes)
        {
            // Pruned edges first: they must not hide the kept ones.
            for (const bool pruned : {true, false})
                for (const RenderNode &node : nodes)
                    if (node.parent >= 0 && shown(p, node) && (node.status == RenderNodeStatus::Pruned) == pruned)
                        drawEdge(p, nodes, node);
        }

        /** \brief Node markers, drawn above the trajectory: visited replan points lie on it. */
        void drawTreeNodes(const Painter &p, const std::vector<RenderNode> &nodes)
        {
            for (const RenderNode &node : nodes)
                if (shown(p, node))
                    drawMarker(p, statusMarker(node.status), node.point, nodeRadius(p.options, node.status),
                               statusColour(p.options.palette, node.status));
        }
    }  // namespace render_detail
}  // namespace ompl_frtree
