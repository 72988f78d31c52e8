#ifndef OMPL_FRTREE_RENDER_RENDER_OPTIONS_
#define OMPL_FRTREE_RENDER_RENDER_OPTIONS_

namespace ompl_frtree
{
    /** \brief A colour with opacity, each channel in [0, 1]. */
    struct RenderColour
    {
        double r{0.0};  ///< red
        double g{0.0};  ///< green
        double b{0.0};  ///< blue
        double a{1.0};  ///< opacity (1 = opaque)
    };

    /** \brief The colours of every drawn element. Status colours are distinct in hue and, with the markers
        (disc, square, cross), readable without colour vision. */
    struct RenderPalette
    {
        RenderColour background{1.0, 1.0, 1.0, 1.0};         ///< the image outside the world
        RenderColour worldFloor{0.97, 0.97, 0.96, 1.0};      ///< inside the world bounds
        RenderColour bounds{0.15, 0.15, 0.15, 1.0};          ///< the world's bounding walls
        RenderColour obstacle{0.33, 0.33, 0.36, 1.0};        ///< circles, boxes, polygons, grid cells
        RenderColour region{0.25, 0.55, 0.95, 0.14};         ///< free region fill
        RenderColour regionOutline{0.25, 0.55, 0.95, 0.45};  ///< free region outline
        RenderColour corridor{1.0, 0.80, 0.15, 0.30};        ///< the current corridor's fill
        RenderColour scanPoint{0.85, 0.10, 0.60, 0.85};      ///< scan end points
        RenderColour scanRay{0.85, 0.10, 0.60, 0.06};        ///< scan rays (when drawn)
        RenderColour open{0.10, 0.65, 0.20, 1.0};            ///< open tree nodes and their edges
        RenderColour visited{0.10, 0.35, 0.85, 1.0};         ///< visited tree nodes and their edges
        RenderColour dead{0.85, 0.12, 0.12, 1.0};            ///< dead tree nodes and their edges
        RenderColour pruned{0.55, 0.55, 0.55, 0.8};          ///< pruned tree nodes and their edges (when drawn)
        RenderColour intermediateGoal{1.0, 0.50, 0.0, 1.0};  ///< intermediate goal markers
        RenderColour path{0.05, 0.05, 0.05, 1.0};            ///< the executed trajectory
        RenderColour footprint{0.50, 0.25, 0.70, 0.85};      ///< footprint outlines along the trajectory
        RenderColour robot{0.50, 0.25, 0.70, 0.45};          ///< the current robot footprint fill
        RenderColour start{0.0, 0.70, 0.75, 1.0};            ///< start pose
        RenderColour goal{0.90, 0.70, 0.0, 1.0};             ///< goal marker and tolerance circle
        RenderColour sensorRange{0.85, 0.10, 0.60, 0.35};    ///< the sensor range circle, or the field of view
        RenderColour text{0.05, 0.05, 0.05, 1.0};            ///< title, legend, scale bar
        RenderColour outline{0.0, 0.0, 0.0, 1.0};            ///< marker outlines
    };

    /** \brief How a RenderScene becomes a picture. Sizes are in image pixels (SVG: points) unless said
        otherwise. */
    struct RenderOptions
    {
        /** \brief World-to-image scale (>= 0); 0: automatic, the map's longer side autoMapSide pixels. Reduced
            if the map would exceed maxImageSide. */
        double pixelsPerMetre{0.0};
        int autoMapSide{1000};         ///< the map's longer side (pixels) with the automatic scale (> 0)
        int maxImageSide{6000};        ///< largest width or height of the map part of the image (> 0)
        int margin{24};                ///< blank border around the map (>= 0)
        int legendWidth{230};          ///< width of the legend panel right of the map (>= 0; 0: no legend)
        double fontSize{14.0};         ///< legend and scale bar text (> 0); the title is 1.3 times larger
        bool drawRays{false};          ///< draw every scan beam as a faint ray from its origin
        bool drawPruned{false};        ///< draw pruned tree nodes (grey, small, dotted edges)
        double footprintSpacing{1.0};  ///< metres of trajectory between drawn footprints (<= 0: none)
        double pathWidth{2.5};         ///< trajectory line width
        double edgeWidth{2.0};         ///< tree edge line width
        double outlineWidth{1.0};      ///< region, footprint and marker outline width
        double nodeRadius{5.0};        ///< tree node marker radius
        double markerRadius{9.0};      ///< start, goal and intermediate goal marker radius
        double scanPointRadius{1.6};   ///< scan point radius
        double dashLength{6.0};        ///< dash length of dead edges, the goal tolerance and the sensor range
        double legendRowHeight{1.7};   ///< legend row height, in font sizes
        RenderPalette palette;         ///< colours
    };
}  // namespace ompl_frtree

#endif
