set_property(DIRECTORY PROPERTY LABELS materials)
# tests for the materials layer: EOS, strength models, JH-2, Jaumann rotation, the material
# point driver and the library data files. Each executable links the object library.
function(shard_materials_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE shard_materials GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${SHARD_WARNINGS})
  gtest_discover_tests(${name})
endfunction()

shard_materials_test(test_materials_eos test_eos.cpp)
shard_materials_test(test_materials_jh2 test_jh2.cpp)
shard_materials_test(test_materials_jh2_options test_jh2_options.cpp)
shard_materials_test(test_materials_point test_material_point.cpp)
shard_materials_test(test_materials_jaumann test_jaumann.cpp)
shard_materials_test(test_materials_jh2_elastic_pack test_jh2_elastic_pack.cpp)
shard_materials_test(test_materials_johnson_cook test_johnson_cook.cpp)
shard_materials_test(test_materials_library test_library.cpp)
target_link_libraries(test_materials_library PRIVATE tomlplusplus::tomlplusplus)
