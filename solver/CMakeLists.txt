# The solver library. Each folder is one stage of the pipeline and lists its own sources:
#   core/           shared small types and the input-error type
#   geometry/       polygon predicates (area, simplicity, overlap)
#   model/          the JSON model format: data structures, reader, validation
#   mesh/           blocks -> triangles, block interfaces (joint segment pairs)
#   mechanics/      element, joint and contact laws (one law per file pair)
#   analysis/       assembly, explicit dynamics, static Newton solver, boundary conditions, loads
#   identification/ genetic algorithm, Ceres refinement, parallel evaluation
#   io/             CSV and VTK writers, atomic files
#   builders/       generators of the paper's structures (wall, bridge, vault)
#   vault/          the buried vault study: Table 5 conditions, Eq. 4, identification
#   cli/            the `femdem` command
add_library(femdem_solver STATIC)
add_library(femdem::solver ALIAS femdem_solver)
target_include_directories(femdem_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(femdem_solver
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Ceres::ceres Threads::Threads
  PRIVATE femdem::warnings)

foreach(stage core geometry model mesh mechanics analysis identification io builders vault)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

add_subdirectory(cli)
