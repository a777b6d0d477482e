cmake_minimum_required(VERSION 3.16)
# Release builds use -O2 (as Debian builds VTK) unless the user chose other flags: a
# cache default set before project(), so that CMake does not put its -O3 there.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of Release builds")
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of Release builds")
project(VTKIllustration VERSION 0.1.0 LANGUAGES C CXX)

# Illustrative line drawings for VTK: feature lines, exact visibility, vector and
# raster export.  Builds as an external VTK module set against an installed VTK 9.1.

if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(CCACHE_PROGRAM ccache)
if (CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif ()

include(GNUInstallDirs)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(ILLUSTRATION_WRAP_PYTHON "Wrap the modules for Python" ON)
option(BUILD_TESTING "Build the tests" ON)
option(ILLUSTRATION_BUILD_BENCHMARKS "Build the benchmark programs" ON)

set(_illustration_vtk_components
  CommonComputationalGeometry CommonCore CommonDataModel CommonExecutionModel CommonMath
  CommonTransforms CommonSystem
  FiltersCore FiltersGeneral FiltersModeling FiltersSources
  IOCore IOExport IOGeometry IOImage IOPLY IOXML IOLegacy
  InteractionWidgets ParallelCore RenderingCore RenderingOpenGL2)
# The ParaView plug-in is a configuration of its own: ParaView 5.11 (Debian) bundles its
# own VTK 9.2, whose binaries do not mix with Debian's VTK 9.1, so the modules are built a
# second time against it, inside the plug-in (Wrapping/ParaView; setup.sh paraview).
option(ILLUSTRATION_PARAVIEW_PLUGIN
  "Build the ParaView plug-in against ParaView's VTK instead of the modules against VTK" OFF)
if (ILLUSTRATION_PARAVIEW_PLUGIN)
  find_package(ParaView 5.11 REQUIRED
    COMPONENTS RemotingCore RemotingServerManager RemotingViews VTKExtensionsCore)
  find_package(VTK REQUIRED COMPONENTS ${_illustration_vtk_components})
else ()
  if (ILLUSTRATION_WRAP_PYTHON)
    list(APPEND _illustration_vtk_components Python WrappingPythonCore)
  endif ()
  # ParallelMPI only for the test of distributed runs (TestDistributedLines).
  find_package(VTK 9.1 REQUIRED COMPONENTS ${_illustration_vtk_components}
    OPTIONAL_COMPONENTS ParallelMPI)
endif ()

# Third-party libraries, all from Debian's packages.
find_package(embree 3 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(PNG REQUIRED)
find_package(TIFF REQUIRED)
# Debian 12's OpenImageIO target lists /usr/include/opencv4 even when OpenCV's
# headers are absent; drop include directories that do not exist.
foreach (_oiio_target IN ITEMS OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if (TARGET ${_oiio_target})
    get_target_property(_oiio_inc ${_oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
    if (_oiio_inc)
      set(_oiio_kept)
      foreach (_dir IN LISTS _oiio_inc)
        if (EXISTS "${_dir}" OR _dir MATCHES "\\$<")
          list(APPEND _oiio_kept "${_dir}")
        endif ()
      endforeach ()
      set_target_properties(${_oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_kept}")
    endif ()
  endif ()
endforeach ()
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)

# The modules, one per dependency (as VTK splits IO/ExportPDF from IO/Export):
#   Filters/Core         Illustration::Core          view, object hierarchy, array names
#   Filters/Lines        Illustration::Lines         scene surface, feature lines, paths, visibility (Embree)
#   Filters/Stylization  Illustration::Stylization   spatial effects, line styles
#   IO/Scene             Illustration::SceneIO       scene documents and mesh files (nlohmann-json, tinygltf)
#   Rendering/Drawing    Illustration::Drawing       render-window mapper and exporter; SVG/PDF/EPS (Cairo), PNG/TIFF (libpng, libtiff), GIF (OpenImageIO plug-in)
#   Rendering/Widgets    Illustration::Widgets       VTK's widgets bound to the effects
# Each has its own Testing/Cxx (vtk_add_test_cxx).
set(ILLUSTRATION_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the shared test meshes (see its SOURCES.md)")
set(illustration_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Core/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Lines/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Stylization/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/IO/Scene/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/Drawing/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/Widgets/vtk.module")
if (BUILD_TESTING)
  enable_testing()
  include(CTest)
  include(ExternalData)
endif ()
if (ILLUSTRATION_PARAVIEW_PLUGIN)
  add_subdirectory(Wrapping/ParaView)
  return ()
endif ()
vtk_module_scan(
  MODULE_FILES ${illustration_module_files}
  REQUEST_MODULES
    Illustration::Core
    Illustration::Lines
    Illustration::Stylization
    Illustration::SceneIO
    Illustration::Drawing
    Illustration::Widgets
  PROVIDES_MODULES illustration_modules
  ENABLE_TESTS "${BUILD_TESTING}")

vtk_module_build(
  MODULES ${illustration_modules}
  INSTALL_EXPORT IllustrationModules
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtkillustration"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtkillustration"
  TEST_DATA_TARGET IllustrationData
  VERSION "${PROJECT_VERSION}"
  SOVERSION 1)
if (BUILD_TESTING)
  # The tests read ../shared/data directly (NO_DATA): nothing is ever downloaded.
  set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData")
  ExternalData_add_target(IllustrationData)
endif ()

if (ILLUSTRATION_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif ()

add_subdirectory(Examples)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
