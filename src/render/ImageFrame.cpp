#include "ompl_frtree/render/ImageFrame.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    namespace
    {
        /** \brief Title row height in font sizes (the title is 1.3 font sizes tall, plus spacing). */
        constexpr double titleRowFontSizes = 2.2;
        /** \brief Scale bar row height in font sizes (bar, tick labels, spacing). */
        constexpr double scaleBarRowFontSizes = 3.0;

        void check(bool ok, const std::string &field, double value, const char *rule)
        {
            require(ok, "RenderOptions::" + field, std::string("must be ") + rule, value);
        }

        void validate(const Box2 &world, const RenderOptions &o)
        {
            if (world.isEmpty() || !world.min().allFinite() || !world.max().allFinite() ||
                (world.sizes().array() <= 0.0).any())
                throw std::invalid_argument("RenderScene: the world bounds are empty or not finite");
            check(std::isfinite(o.pixelsPerMetre) && o.pixelsPerMetre >= 0.0, "pixelsPerMetre", o.pixelsPerMetre,
                  "non-negative (0: automatic)");
            check(o.autoMapSide > 0, "autoMapSide", o.autoMapSide, "positive");
            check(o.maxImageSide > 0, "maxImageSide", o.maxImageSide, "positive");
            check(o.margin >= 0, "margin", o.margin, "non-negative");
            check(o.legendWidth >= 0, "legendWidth", o.legendWidth, "non-negative");
            check(std::isfinite(o.fontSize) && o.fontSize > 0.0, "fontSize", o.fontSize, "positive");
        }
    }  // namespace

    ImageFrame::ImageFrame(const Box2 &world, const RenderOptions &options, const Eigen::Vector2d &panelSize)
        : world_(world)
    {
        validate(world, options);
        const Eigen::Vector2d extent = world.sizes();
        const double chosen =
            options.pixelsPerMetre > 0.0 ? options.pixelsPerMetre : options.autoMapSide / extent.maxCoeff();
        pixelsPerMetre_ = std::min(chosen, options.maxImageSide / extent.maxCoeff());
        const Eigen::Vector2d mapSize = (extent * pixelsPerMetre_).array().ceil();
        const double margin = options.margin;
        const double titleHeight = std::ceil(titleRowFontSizes * options.fontSize);
        const double scaleHeight = std::ceil(scaleBarRowFontSizes * options.fontSize);

        titleOrigin_ = {margin, margin};
        const Eigen::Vector2d mapMin(margin, margin + titleHeight);
        map_ = Box2(mapMin, mapMin + mapSize);
        scaleBarOrigin_ = {margin, map_.max().y()};
        legendOrigin_ = {map_.max().x() + margin, mapMin.y()};

        const bool panel = options.legendWidth > 0;
        const double panelWidth = panel ? margin + std::max<double>(options.legendWidth, panelSize.x()) : 0.0;
        const double bodyHeight = std::max(mapSize.y() + scaleHeight, panel ? std::max(panelSize.y(), 0.0) : 0.0);
        width_ = static_cast<int>(std::ceil(map_.max().x() + panelWidth + margin));
        height_ = static_cast<int>(std::ceil(mapMin.y() + bodyHeight + margin));
    }

    Eigen::Vector2d ImageFrame::toImage(const Eigen::Vector2d &p) const
    {
        // y up in the world, down in the image: the world's top edge is the map's top edge.
        return {map_.min().x() + (p.x() - world_.min().x()) * pixelsPerMetre_,
                map_.min().y() + (world_.max().y() - p.y()) * pixelsPerMetre_};
    }

    Eigen::Vector2d ImageFrame::toWorld(const Eigen::Vector2d &q) const
    {
        return {world_.min().x() + (q.x() - map_.min().x()) / pixelsPerMetre_,
                world_.max().y() - (q.y() - map_.min().y()) / pixelsPerMetre_};
    }
}  // namespace ompl_frtree
