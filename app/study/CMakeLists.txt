# The paper's user study in closed-loop simulation (docs/study.md): the operator model, the
# assembly's robot programs and the runs (cellguard_study).
add_library(cellguard_study
  study_result.cpp
  operator_model.cpp
  assembly_plan.cpp
  operator_agent.cpp
  study_run.cpp
  study_batch.cpp
)
target_include_directories(cellguard_study PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/../generated)
target_link_libraries(cellguard_study PUBLIC cellguard_run cellguard_sim PRIVATE cellguard_warnings)
