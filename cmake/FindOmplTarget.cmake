# OMPL 1.5.2 ships no imported target: wrap its variables in one. Imported include directories are treated as
# SYSTEM, which keeps OMPL's own pedantic warnings out of our build. Shared by the build and the installed config.
if(NOT TARGET ompl_frtree::ompl)
    add_library(ompl_frtree::ompl INTERFACE IMPORTED)
    set_target_properties(ompl_frtree::ompl PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
        INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
