#ifndef OMPL_FRTREE_RENDER_IMAGE_FRAME_
#define OMPL_FRTREE_RENDER_IMAGE_FRAME_

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/render/RenderOptions.h"

namespace ompl_frtree
{
    /** \brief The layout of a picture and the world-to-image transform. The image holds, inside a margin, a
        title row on top, the map of the world bounds (x right, y up, a fixed number of pixels per metre) with a
        scale bar row under it, and the legend panel to the right of the map. Image coordinates are pixels
        from the top-left corner (SVG: points). */
    class ImageFrame
    {
    public:
        /** \brief The layout for a world with bounds \e world, a legend panel of (at least) \e panelSize pixels
            (width, height; the width is at least options.legendWidth, and there is no panel when that is 0),
            and \e options (scale, margins, font size). Throws std::invalid_argument naming the field if the
            bounds are empty or not finite or an option is out of range. */
        ImageFrame(const Box2 &world, const RenderOptions &options,
                   const Eigen::Vector2d &panelSize = Eigen::Vector2d::Zero());

        /** \brief Image position of the world point \e p. */
        Eigen::Vector2d toImage(const Eigen::Vector2d &p) const;

        /** \brief World position of the image point \e q (inverse of toImage). */
        Eigen::Vector2d toWorld(const Eigen::Vector2d &q) const;

        /** \brief A world length in pixels. */
        double toPixels(double metres) const { return metres * pixelsPerMetre_; }

        /** \brief The scale actually used: options.pixelsPerMetre (or the automatic scale), reduced if the map
            would exceed maxImageSide. */
        double pixelsPerMetre() const { return pixelsPerMetre_; }

        /** \brief Image width in pixels. */
        int width() const { return width_; }

        /** \brief Image height in pixels. */
        int height() const { return height_; }

        /** \brief The world bounds drawn. */
        const Box2 &world() const { return world_; }

        /** \brief The map's rectangle in image coordinates (the world bounds). */
        const Box2 &map() const { return map_; }

        /** \brief Top-left corner of the title row. */
        Eigen::Vector2d titleOrigin() const { return titleOrigin_; }

        /** \brief Top-left corner of the scale bar row (under the map). */
        Eigen::Vector2d scaleBarOrigin() const { return scaleBarOrigin_; }

        /** \brief Top-left corner of the legend panel (right of the map). */
        Eigen::Vector2d legendOrigin() const { return legendOrigin_; }

    private:
        Box2 world_;
        Box2 map_;
        double pixelsPerMetre_{1.0};
        int width_{0};
        int height_{0};
        Eigen::Vector2d titleOrigin_{0.0, 0.0};
        Eigen::Vector2d scaleBarOrigin_{0.0, 0.0};
        Eigen::Vector2d legendOrigin_{0.0, 0.0};
    };
}  // namespace ompl_frtree

#endif
