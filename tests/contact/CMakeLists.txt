femdem_add_gtest(NAME test_contact LABEL unit SOURCES
  test_contact_broad_phase.cpp test_contact_element.cpp test_contact_narrow_phase.cpp)
femdem_add_gtest(NAME test_contact_verification LABEL verification SOURCES
  test_contact_manager.cpp test_contact_dynamics.cpp test_contact_on_meshes.cpp)
