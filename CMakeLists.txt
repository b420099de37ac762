cmake_minimum_required(VERSION 3.16)
# C as well as C++: Debian's VTK pulls in MPI's C configuration.
project(PhysCam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
include(CTest)

option(PHYSCAM_WRAP_PYTHON "Wrap the PhysCam modules for Python (package physcam)" ON)
option(PHYSCAM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PHYSCAM_BUILD_FUZZERS "Build the libFuzzer programs (clang; scripts/fuzz)" OFF)

# The Python that python3-vtk9 is built for: Debian's, not another one first on PATH.
if (PHYSCAM_WRAP_PYTHON AND NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the wrapping")
endif ()

# The module needs CommonCore, CommonDataModel, CommonMath, RenderingCore,
# IOXML and jsoncpp; the
# examples and the tests render. All are asked for here, once: VTK's imported
# targets are created by the first find_package(VTK).
set(physcam_vtk_components CommonCore CommonDataModel CommonExecutionModel CommonMath RenderingCore jsoncpp
  FiltersCore FiltersGeometry FiltersSources ParallelCore InteractionStyle RenderingOpenGL2 RenderingFreeType
  IOImage IOGeometry IOLegacy IOPLY IOXML
  # The walkthrough: importers, volumes, widgets and charts.
  IOImport RenderingVolume RenderingVolumeOpenGL2 InteractionWidgets RenderingAnnotation
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2)
if (BUILD_TESTING)
  list(APPEND physcam_vtk_components TestingRendering IOExport)
endif ()
if (PHYSCAM_WRAP_PYTHON)
  list(APPEND physcam_vtk_components Python)
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS ${physcam_vtk_components})

# Libraries find each other and VTK from the build tree and from the prefix.
# Relative, so that an installed tree can be moved: programs in bin/, libraries
# in lib/, and the Python modules in lib/pythonX.Y/site-packages/physcam/.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN;$ORIGIN/../../..")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# The device protocols: plain C++, the base of PhysCam::Devices.
add_subdirectory(Devices/Protocols)

# PhysCam::Interactor, and PhysCam::Devices (which depends on it).
set(physcam_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Interactor/vtk.module")
set(physcam_requested_modules PhysCam::Interactor)
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Devices/vtk.module")
  list(APPEND physcam_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Devices/vtk.module")
  list(APPEND physcam_requested_modules PhysCam::Devices)
endif ()
vtk_module_scan(
  MODULE_FILES      ${physcam_module_files}
  REQUEST_MODULES   ${physcam_requested_modules}
  PROVIDES_MODULES  physcam_modules
  ENABLE_TESTS      OFF)

vtk_module_build(
  MODULES             ${physcam_modules}
  PACKAGE             PhysCam
  INSTALL_EXPORT      PhysCam
  INSTALL_HEADERS     ON
  # include/physcam: on the include path, so that VTK-style bare includes
  # work; include/ is on it too (each module adds it), for <physcam/...>.
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/physcam"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/PhysCam"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0"
  TEST_DIRECTORY_NAME NONE)

if (PHYSCAM_WRAP_PYTHON)
  set(PHYSCAM_PYTHON_DESTINATION
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where the physcam Python package is installed, relative to the prefix")
  vtk_module_wrap_python(
    MODULES            ${physcam_modules}
    TARGET             PhysCam::Python
    INSTALL_EXPORT     PhysCamPython
    PYTHON_PACKAGE     "physcam"
    MODULE_DESTINATION "${PHYSCAM_PYTHON_DESTINATION}"
    CMAKE_DESTINATION  "${CMAKE_INSTALL_LIBDIR}/cmake/PhysCam"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC       OFF
    INSTALL_HEADERS    ON)
  configure_file(Interactor/Python/__init__.py
    "${CMAKE_BINARY_DIR}/${PHYSCAM_PYTHON_DESTINATION}/physcam/__init__.py" COPYONLY)
  install(FILES Interactor/Python/__init__.py
    DESTINATION "${PHYSCAM_PYTHON_DESTINATION}/physcam")
  set(PHYSCAM_BUILD_PYTHONPATH "${CMAKE_BINARY_DIR}/${PHYSCAM_PYTHON_DESTINATION}")
  # physcam.web, the view in a browser (Web/): pure Python over the package,
  # with its page's script and style. Its data-folder note says where the
  # built-in building is, in the build tree and once installed.
  file(GLOB_RECURSE physcam_web_files RELATIVE "${PROJECT_SOURCE_DIR}/Web/Python/physcam/web"
    CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/Web/Python/physcam/web/*.py"
    "${PROJECT_SOURCE_DIR}/Web/Python/physcam/web/assets/*")
  foreach (f IN LISTS physcam_web_files)
    configure_file("Web/Python/physcam/web/${f}"
      "${CMAKE_BINARY_DIR}/${PHYSCAM_PYTHON_DESTINATION}/physcam/web/${f}" COPYONLY)
    get_filename_component(folder "${f}" DIRECTORY)
    install(FILES "Web/Python/physcam/web/${f}"
      DESTINATION "${PHYSCAM_PYTHON_DESTINATION}/physcam/web/${folder}")
  endforeach ()
  file(WRITE "${CMAKE_BINARY_DIR}/${PHYSCAM_PYTHON_DESTINATION}/physcam/web/data-folder"
    "${PROJECT_SOURCE_DIR}/Data\n")
  file(WRITE "${CMAKE_BINARY_DIR}/physcam-web-data-folder" "${CMAKE_INSTALL_FULL_DATADIR}/physcam/Data\n")
  install(FILES "${CMAKE_BINARY_DIR}/physcam-web-data-folder"
    DESTINATION "${PHYSCAM_PYTHON_DESTINATION}/physcam/web" RENAME data-folder)
endif ()

# find_package(PhysCam) for applications.
include(CMakePackageConfigHelpers)
configure_package_config_file(CMake/PhysCamConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/PhysCam/PhysCamConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PhysCam")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/PhysCam/PhysCamConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/PhysCam/PhysCamConfig.cmake"
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/PhysCam/PhysCamConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PhysCam")

add_subdirectory(Examples)
if (PHYSCAM_BUILD_FUZZERS)
  add_subdirectory(Testing/Fuzz)
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
