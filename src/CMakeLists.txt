# The simulation library: everything but the command-line front end.
file(GLOB_RECURSE STARLING_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER STARLING_LIB_SOURCES EXCLUDE REGEX "/cli/")
# The sweep's MPI driver, or its stand-in without MPI (option STARLING_MPI): an
# object library of its own, so only it sees MPI's headers and switching the
# option on an existing build tree recompiles one file (as .ci/run does).
list(FILTER STARLING_LIB_SOURCES EXCLUDE REGEX "/sweep/mpi_(sweep|stub)\\.cpp$")
if(STARLING_MPI)
  add_library(starling_mpi_driver OBJECT sweep/mpi_sweep.cpp)
  target_link_libraries(starling_mpi_driver PRIVATE MPI::MPI_CXX)
else()
  add_library(starling_mpi_driver OBJECT sweep/mpi_stub.cpp)
endif()
target_include_directories(starling_mpi_driver PRIVATE ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starling_mpi_driver PRIVATE Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json TBB::tbb
                                                  starling_flags)

add_library(starling_core STATIC ${STARLING_LIB_SOURCES} $<TARGET_OBJECTS:starling_mpi_driver>)
target_include_directories(starling_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starling_core
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json TBB::tbb starling_flags
  PRIVATE PkgConfig::BULLET PkgConfig::MUPARSER PkgConfig::XXHASH tinyobjloader::tinyobjloader)
target_compile_definitions(starling_core PUBLIC STARLING_VERSION="${PROJECT_VERSION}")

if(STARLING_MPI)
  target_link_libraries(starling_core PRIVATE $<LINK_ONLY:MPI::MPI_CXX>)  # link only: no MPI flags for the rest
endif()
