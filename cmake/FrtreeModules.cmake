# One OBJECT library per layer (src/<layer>/*.cpp), so each layer builds and is tested with only the layers
# below it; each installed shared library (ompl_frtree, ompl_frtree_baselines, ompl_frtree_render) is made of the
# layers that name it as their LIBRARY.

# Fails the configuration if one of <files> (of <what>, e.g. "layer planner") includes a header
# "ompl_frtree/<other>/..." of a layer that is not in <closure>: the layering rule for headers, which linking alone
# does not check.
function(frtree_check_includes what closure)
    foreach(file ${ARGN})
        file(STRINGS ${file} includes REGEX "^#include \"ompl_frtree/[a-z_]+/")
        foreach(line ${includes})
            string(REGEX REPLACE "^#include \"ompl_frtree/([a-z_]+)/.*" "\\1" used "${line}")
            if(NOT used IN_LIST closure)
                message(FATAL_ERROR "layering: ${file} (${what}) includes ompl_frtree/${used}/, which ${what} may "
                                    "not use (it may use: ${closure})")
            endif()
        endforeach()
    endforeach()
endfunction()

# The check above for the sources and headers of <layer> (src/<layer>, include/ompl_frtree/<layer>), which may use
# <layer> and the layers below it (<closure>).
function(frtree_check_layer_includes layer closure)
    file(GLOB files "${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp" "${PROJECT_SOURCE_DIR}/src/${layer}/*.h"
         "${PROJECT_SOURCE_DIR}/include/ompl_frtree/${layer}/*.h")
    frtree_check_includes("layer ${layer}" "${closure}" ${files})
endfunction()

# frtree_layer(<name> [DEPENDS <lower layers>...] [PUBLIC <libs>...] [PRIVATE <libs>...] [LIBRARY <library>])
# LIBRARY is the installed shared library the layer's objects go into (default ompl_frtree).
function(frtree_layer name)
    cmake_parse_arguments(ARG "" "LIBRARY" "DEPENDS;PUBLIC;PRIVATE" ${ARGN})
    if(NOT ARG_LIBRARY)
        set(ARG_LIBRARY ompl_frtree)
    endif()
    file(GLOB sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${name}/*.cpp")
    set(closure ${name})
    foreach(dep ${ARG_DEPENDS})
        get_property(dep_closure GLOBAL PROPERTY FRTREE_CLOSURE_${dep})
        list(APPEND closure ${dep_closure})
    endforeach()
    list(REMOVE_DUPLICATES closure)
    set_property(GLOBAL PROPERTY FRTREE_CLOSURE_${name} "${closure}")
    set_property(GLOBAL APPEND PROPERTY FRTREE_LAYER_NAMES ${name})
    frtree_check_layer_includes(${name} "${closure}")
    if(NOT sources)
        return()
    endif()
    set(target frtree_objects_${name})
    add_library(${target} OBJECT ${sources})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_include_directories(${target} PUBLIC
        $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_compile_options(${target} PRIVATE ${FRTREE_WARNINGS})
    foreach(dep ${ARG_DEPENDS})
        if(TARGET frtree_objects_${dep})
            target_link_libraries(${target} PUBLIC frtree_objects_${dep})
        endif()
    endforeach()
    target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
    set_property(GLOBAL APPEND PROPERTY FRTREE_LAYER_TARGETS ${target})
    set_property(GLOBAL APPEND PROPERTY FRTREE_LIBRARY_LAYERS_${ARG_LIBRARY} ${target})
    set_property(GLOBAL APPEND PROPERTY FRTREE_LIBRARY_PUBLIC_${ARG_LIBRARY} ${ARG_PUBLIC})
    set_property(GLOBAL APPEND PROPERTY FRTREE_LIBRARY_PRIVATE_${ARG_LIBRARY} ${ARG_PRIVATE})
endfunction()

# frtree_library(<name> EXPORT_NAME <name> EXPORT <export set> [DEPENDS <libraries>...]): the installed shared
# library <name> of the layers that name it, exported as ompl_frtree::<EXPORT_NAME> in <EXPORT>. It is linked with
# --no-undefined (where the linker has it), so a library that uses a layer of another library it does not DEPEND
# on (the core using a baseline, say) fails to link.
function(frtree_library name)
    cmake_parse_arguments(ARG "" "EXPORT_NAME;EXPORT" "DEPENDS" ${ARGN})
    get_property(layers GLOBAL PROPERTY FRTREE_LIBRARY_LAYERS_${name})
    get_property(public_libs GLOBAL PROPERTY FRTREE_LIBRARY_PUBLIC_${name})
    get_property(private_libs GLOBAL PROPERTY FRTREE_LIBRARY_PRIVATE_${name})
    if(NOT layers)
        message(FATAL_ERROR "library ${name}: no layer has sources")
    endif()
    list(REMOVE_DUPLICATES public_libs)
    if(private_libs)
        list(REMOVE_DUPLICATES private_libs)
    endif()
    set(objects "")
    foreach(t ${layers})
        list(APPEND objects $<TARGET_OBJECTS:${t}>)
    endforeach()
    add_library(${name} SHARED ${objects})
    add_library(ompl_frtree::${ARG_EXPORT_NAME} ALIAS ${name})
    set_target_properties(${name} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                             EXPORT_NAME ${ARG_EXPORT_NAME})
    target_include_directories(${name} PUBLIC
        $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${name} PUBLIC ${ARG_DEPENDS} ompl_frtree::ompl ${public_libs} PRIVATE ${private_libs})
    if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
        target_link_options(${name} PRIVATE -Wl,--no-undefined)
    endif()
    install(TARGETS ${name} EXPORT ${ARG_EXPORT}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    install(EXPORT ${ARG_EXPORT} NAMESPACE ompl_frtree:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_frtree)
endfunction()

# Links <target> with the object files of <layer> and of every layer below it (object files do not propagate).
function(frtree_link_layers target)
    frtree_layer_closure(all ${ARGN})
    foreach(layer ${all})
        if(TARGET frtree_objects_${layer})
            target_link_libraries(${target} PRIVATE frtree_objects_${layer})
            get_target_property(private_libs frtree_objects_${layer} LINK_LIBRARIES)
            if(NOT private_libs)  # a layer that links nothing has no LINK_LIBRARIES property (NOTFOUND)
                set(private_libs "")
            endif()
            foreach(lib ${private_libs})
                if(NOT lib MATCHES "^frtree_objects_")
                    target_link_libraries(${target} PRIVATE ${lib})
                endif()
            endforeach()
        endif()
    endforeach()
endfunction()

# The layers <layers> use, themselves included, in <out>.
function(frtree_layer_closure out)
    set(all "")
    foreach(layer ${ARGN})
        get_property(closure GLOBAL PROPERTY FRTREE_CLOSURE_${layer})
        list(APPEND all ${closure})
    endforeach()
    list(REMOVE_DUPLICATES all)
    set(${out} ${all} PARENT_SCOPE)
endfunction()

# frtree_executable(<name> SOURCES <files> LAYERS <layers> [LIBS <libs>] [CHECK_INCLUDES]): a program in build/bin.
# With CHECK_INCLUDES its sources (and the headers beside them) may include only the layers it links.
function(frtree_executable name)
    cmake_parse_arguments(ARG "CHECK_INCLUDES" "" "SOURCES;LAYERS;LIBS" ${ARGN})
    if(ARG_CHECK_INCLUDES)
        frtree_layer_closure(closure ${ARG_LAYERS})
        set(files "")
        foreach(source ${ARG_SOURCES})
            get_filename_component(source ${source} ABSOLUTE)
            get_filename_component(dir ${source} DIRECTORY)
            file(GLOB headers "${dir}/*.h")
            list(APPEND files ${source} ${headers})
        endforeach()
        list(REMOVE_DUPLICATES files)
        frtree_check_includes("program ${name}" "${closure}" ${files})
    endif()
    add_executable(${name} ${ARG_SOURCES})
    target_compile_options(${name} PRIVATE ${FRTREE_WARNINGS})
    frtree_link_layers(${name} ${ARG_LAYERS})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS})
endfunction()
