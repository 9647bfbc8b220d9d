# The simulation library, one static library per layer (docs/ARCHITECTURE.md, Layers).
# A layer links, and includes the headers of, only the layers it names in DEPENDS and
# theirs; the unit test Layers.* checks every #include against this graph, which
# starling_layer() writes to the build tree's layers.txt.

# starling_layer(NAME FOLDERS dir... SOURCES file... [DEPENDS target...] [PRIVATE target...])
# FOLDERS: the layer's folders under include/starling/ and src/ (render: render/).
function(starling_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 L "" "" "FOLDERS;SOURCES;DEPENDS;PRIVATE")
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${L_DEPENDS} starling_flags PRIVATE ${L_PRIVATE})
  list(JOIN L_FOLDERS "," folders)
  set(layer_deps)
  foreach(dep IN LISTS L_DEPENDS)
    if(dep MATCHES "^starling_")
      list(APPEND layer_deps ${dep})
    endif()
  endforeach()
  list(JOIN layer_deps "," deps)
  set_property(GLOBAL APPEND PROPERTY STARLING_LAYERS "${name} ${folders} ${deps}")
  set_property(GLOBAL APPEND PROPERTY STARLING_LAYER_TARGETS ${name})
endfunction()

starling_layer(starling_common FOLDERS common config
  SOURCES common/file_text.cpp common/number_format.cpp common/progress_line.cpp common/work_pool.cpp config/yaml_map.cpp
  DEPENDS Eigen3::Eigen yaml-cpp)
target_compile_definitions(starling_common PUBLIC STARLING_VERSION="${PROJECT_VERSION}")

# Bullet stays inside this layer: no public header includes it.
starling_layer(starling_world FOLDERS world
  SOURCES world/collision_world.cpp world/ground_and_margins.cpp world/mesh_geometry.cpp world/obj_file.cpp
          world/obstacle_spec.cpp world/surface_mesh.cpp
  DEPENDS starling_common
  PRIVATE PkgConfig::BULLET tinyobjloader::tinyobjloader)

starling_layer(starling_vehicle FOLDERS vehicle
  SOURCES vehicle/fixed_wing.cpp vehicle/gnss.cpp vehicle/wind.cpp
  DEPENDS starling_common)

starling_layer(starling_sensing FOLDERS sensing
  SOURCES sensing/circle_estimate.cpp sensing/oracle_sensor.cpp sensing/perception.cpp sensing/range_sensor.cpp
          sensing/ray_fan.cpp sensing/reading_delay.cpp sensing/segmentation.cpp sensing/tracker.cpp
          sensing/vertical_extent.cpp sensing/wall_chain.cpp
  DEPENDS starling_world)

starling_layer(starling_control FOLDERS control leader
  SOURCES control/collective_pattern.cpp control/evasion_pattern.cpp control/external.cpp
          control/leader_tracking.cpp control/local_following.cpp control/olfati_saber.cpp control/registry.cpp
          control/rotation_latch.cpp control/safety_filter.cpp control/starling_controller.cpp control/starling_params.cpp
          control/topological_set.cpp leader/virtual_leader.cpp
  DEPENDS starling_sensing starling_vehicle
  PRIVATE PkgConfig::MUPARSER)

starling_layer(starling_metrics FOLDERS metrics
  SOURCES metrics/metrics.cpp metrics/run_schema.cpp metrics/summary.cpp
  DEPENDS starling_control starling_world nlohmann_json::nlohmann_json)

# The scenario composes every component's parameter struct, so it sits above them.
starling_layer(starling_scenario FOLDERS scenario
  SOURCES scenario/conditions_preset.cpp scenario/load_scenario.cpp scenario/mesh_obstacle_reader.cpp
          scenario/overrides.cpp scenario/scenario_yaml.cpp scenario/section_readers.cpp scenario/text_guards.cpp
          scenario/validate_scenario.cpp
  DEPENDS starling_control starling_world)

starling_layer(starling_sim FOLDERS sim
  SOURCES sim/initial_state.cpp sim/model.cpp sim/neighbour_grid.cpp sim/neighbour_lists.cpp
          sim/phase_communicate.cpp sim/phase_conditions.cpp sim/phase_decide.cpp sim/phase_evaluate.cpp
          sim/phase_sense.cpp sim/radio.cpp sim/simulation.cpp sim/simulation_totals.cpp sim/state_hash.cpp
          sim/step.cpp sim/workspace.cpp
  DEPENDS starling_scenario starling_metrics
  PRIVATE TBB::tbb PkgConfig::XXHASH)

# Recording a run directory, and run_scenario(): run, record, summarise.
starling_layer(starling_record FOLDERS record
  SOURCES record/atomic_file.cpp record/run_recorder.cpp record/run_scenario.cpp
  DEPENDS starling_sim)

starling_layer(starling_report FOLDERS report
  SOURCES report/claims.cpp report/csv_reader.cpp report/csv_table.cpp report/document.cpp report/figure_data.cpp
          report/figure_panels.cpp report/figures.cpp report/gnuplot.cpp report/plot_run.cpp report/report.cpp
          report/run_data.cpp report/run_dir.cpp report/run_stats.cpp report/run_summary.cpp
  DEPENDS starling_record)

# The sweep's MPI driver, or its stand-in without MPI (option STARLING_MPI): an
# object library of its own, so only it sees MPI's headers and switching the
# option on an existing build tree recompiles one file (as .ci/run does).
if(STARLING_MPI)
  add_library(starling_mpi_driver OBJECT sweep/mpi_sweep.cpp)
  target_link_libraries(starling_mpi_driver PRIVATE MPI::MPI_CXX)
else()
  add_library(starling_mpi_driver OBJECT sweep/mpi_stub.cpp)
endif()
target_include_directories(starling_mpi_driver PRIVATE ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starling_mpi_driver PRIVATE Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json starling_flags)

starling_layer(starling_sweep FOLDERS sweep
  SOURCES sweep/compare.cpp sweep/executor.cpp sweep/plots.cpp sweep/progress.cpp sweep/report_table.cpp
          sweep/result_store.cpp sweep/run_list.cpp sweep/run_row.cpp sweep/statistics.cpp sweep/sweep.cpp
          sweep/sweep_file.cpp sweep/tables.cpp $<TARGET_OBJECTS:starling_mpi_driver>
  DEPENDS starling_report)
if(STARLING_MPI)
  target_link_libraries(starling_sweep PRIVATE $<LINK_ONLY:MPI::MPI_CXX>)  # link only: no MPI flags for the rest
endif()

# Everything but the renderer and the command line, for the tests, benchmarks and Python.
add_library(starling_core INTERFACE)
target_link_libraries(starling_core INTERFACE starling_sweep)
