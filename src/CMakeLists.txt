# The simulation library: everything but the command-line front end.
file(GLOB_RECURSE STARLING_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER STARLING_LIB_SOURCES EXCLUDE REGEX "/cli/")
# The sweep's MPI driver, or its stand-in without MPI (option STARLING_MPI).
if(STARLING_MPI)
  list(FILTER STARLING_LIB_SOURCES EXCLUDE REGEX "/sweep/mpi_stub\\.cpp$")
else()
  list(FILTER STARLING_LIB_SOURCES EXCLUDE REGEX "/sweep/mpi_sweep\\.cpp$")
endif()

add_library(starling_core STATIC ${STARLING_LIB_SOURCES})
target_include_directories(starling_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starling_core
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json TBB::tbb starling_flags
  PRIVATE PkgConfig::BULLET PkgConfig::MUPARSER PkgConfig::XXHASH tinyobjloader::tinyobjloader)
target_compile_definitions(starling_core PUBLIC STARLING_VERSION="${PROJECT_VERSION}")

if(STARLING_MPI)
  target_link_libraries(starling_core PRIVATE MPI::MPI_CXX)
endif()
