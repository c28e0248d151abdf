# GENERATED FILE, DO NOT EDIT: written by nhm-sym 0.1.0 (`make generate`) from
# templates/cmake/CMakeLists.txt.jinja (sympy 1.14.0, casadi 3.8.2, jinja2 3.1.6).
#
# The generated C as a library: a static and a shared library of every function,
# compiled with -Wall -Wextra -Wpedantic -Werror, installable with a find_package config.
#
#   cmake -S generated/c -B build/c -DCMAKE_BUILD_TYPE=Release
#   cmake --build build/c
#   cmake --install build/c --prefix <prefix>
#
# A consumer then needs two lines:
#   find_package(nhm_sym REQUIRED)                         # with CMAKE_PREFIX_PATH=<prefix>
#   target_link_libraries(app PRIVATE nhm_sym::nhm_sym)    # static; or nhm_sym::shared
# or add_subdirectory(<this folder>) instead of find_package. Include "nhm_<function>.h".
#
# For a Cortex-M: -DCMAKE_TOOLCHAIN_FILE=toolchain-cortex-m4f.cmake (float) or
# toolchain-cortex-m7.cmake (double), beside this file; a target without shared libraries
# gets the static one only.
cmake_minimum_required(VERSION 3.16)
project(nhm_sym VERSION 0.1.0 LANGUAGES C)

option(NHM_SYM_REAL_FLOAT "real is float (-DNHM_REAL_FLOAT) instead of double" OFF)
option(NHM_SYM_WERROR "compile the generated C with -Werror" ON)

set(NHM_SYM_SOURCES
    nhm_plant.c
    nhm_plant_lugre.c
    nhm_reduced_plant.c
    nhm_reduced_plant_lugre.c
    nhm_plant_valve.c
    nhm_plant_lugre_valve.c
    nhm_reduced_plant_valve.c
    nhm_reduced_plant_lugre_valve.c
    nhm_paper_ctrl.c
    nhm_paper_reduced_ctrl.c
    nhm_paper_virtual.c
    nhm_paper_reduced_virtual.c
    nhm_reduced_ctrl.c
    nhm_ctrl.c
    nhm_reduced_virtual.c
    nhm_virtual.c
    nhm_rig_reduced_ctrl.c
    nhm_rig_ctrl.c
    nhm_reduced_observer.c
    nhm_observer.c
    nhm_paper_controller.c
    nhm_paper_reduced_controller.c
    nhm_ours_reduced_controller.c
    nhm_ours_controller.c
    nhm_ours_rig_reduced_controller.c
    nhm_ours_rig_controller.c
)
set(NHM_SYM_HEADERS
    nhm_common.h
    nhm_plant.h
    nhm_plant_lugre.h
    nhm_reduced_plant.h
    nhm_reduced_plant_lugre.h
    nhm_plant_valve.h
    nhm_plant_lugre_valve.h
    nhm_reduced_plant_valve.h
    nhm_reduced_plant_lugre_valve.h
    nhm_paper_ctrl.h
    nhm_paper_reduced_ctrl.h
    nhm_paper_virtual.h
    nhm_paper_reduced_virtual.h
    nhm_reduced_ctrl.h
    nhm_ctrl.h
    nhm_reduced_virtual.h
    nhm_virtual.h
    nhm_rig_reduced_ctrl.h
    nhm_rig_ctrl.h
    nhm_reduced_observer.h
    nhm_observer.h
    nhm_paper_controller.h
    nhm_paper_reduced_controller.h
    nhm_ours_reduced_controller.h
    nhm_ours_controller.h
    nhm_ours_rig_reduced_controller.h
    nhm_ours_rig_controller.h
)

include(GNUInstallDirs)

get_property(NHM_SYM_SHARED_OK GLOBAL PROPERTY TARGET_SUPPORTS_SHARED_LIBS)
set(NHM_SYM_KINDS static)
if(NHM_SYM_SHARED_OK)
    list(APPEND NHM_SYM_KINDS shared)
endif()

foreach(kind IN LISTS NHM_SYM_KINDS)
    string(TOUPPER "${kind}" KIND)
    add_library(nhm_sym_${kind} ${KIND} ${NHM_SYM_SOURCES})
    add_library(nhm_sym::${kind} ALIAS nhm_sym_${kind})
    set_target_properties(nhm_sym_${kind} PROPERTIES
        OUTPUT_NAME nhm_sym
        EXPORT_NAME ${kind}
        C_STANDARD 99
        C_STANDARD_REQUIRED ON
        C_EXTENSIONS OFF
        POSITION_INDEPENDENT_CODE ${NHM_SYM_SHARED_OK}
        VERSION ${PROJECT_VERSION}
        SOVERSION ${PROJECT_VERSION_MAJOR}
        PUBLIC_HEADER "${NHM_SYM_HEADERS}")
    if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(nhm_sym_${kind} PRIVATE -Wall -Wextra -Wpedantic
            $<$<BOOL:${NHM_SYM_WERROR}>:-Werror>)
    endif()
    if(NHM_SYM_REAL_FLOAT)
        target_compile_definitions(nhm_sym_${kind} PUBLIC NHM_REAL_FLOAT)
    endif()
    target_include_directories(nhm_sym_${kind} PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/nhm_sym>)
    find_library(NHM_SYM_LIBM m)
    if(NHM_SYM_LIBM)
        target_link_libraries(nhm_sym_${kind} PUBLIC m)
    endif()
endforeach()
add_library(nhm_sym::nhm_sym ALIAS nhm_sym_static)

list(TRANSFORM NHM_SYM_KINDS PREPEND nhm_sym_ OUTPUT_VARIABLE NHM_SYM_TARGETS)
install(TARGETS ${NHM_SYM_TARGETS}
    EXPORT nhm_symTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nhm_sym)
install(EXPORT nhm_symTargets
    NAMESPACE nhm_sym::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nhm_sym)

include(CMakePackageConfigHelpers)
configure_package_config_file(nhm_symConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/nhm_symConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nhm_sym)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nhm_symConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/nhm_symConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/nhm_symConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nhm_sym)
