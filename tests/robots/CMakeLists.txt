# The shipped robot files against independent truth (test_robot_files.py, Debian's python3 with
# numpy and yaml): the UR5e URDF against UR's published DH, centres of mass and ur_description's
# tensors and frames; the PUMA URDF against its YAML. One ctest per unittest class.
foreach(class Ur5eUrdf Ur5eSidecar PumaUrdf)
  add_test(NAME robot_files_${class}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_robot_files.py -v ${class})
endforeach()
# The committed PUMA URDF and sidecar are what scripts/robot_urdf.py makes of puma560.yaml.
add_test(NAME robot_urdf_check
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/robot_urdf.py --check
                 ${CMAKE_SOURCE_DIR}/robots/puma560/puma560.yaml)
# The URDF loader: the PUMA URDF against its YAML, the UR5e, refusals (test_urdf_file); the model
# from a URDF against KDL built from urdfdom's own parse (test_urdf_vs_kdl).
find_package(orocos_kdl REQUIRED)
opspace_add_test(test_urdf_file SOURCES test_urdf_file.cpp LIBS opspace_config)
opspace_add_test(test_urdf_vs_kdl SOURCES test_urdf_vs_kdl.cpp
                 LIBS opspace_config urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
target_include_directories(test_urdf_vs_kdl SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
# The Python checks run no program of this build: the same under ASan, so left out of it.
opspace_asan_skip("runs no program of this build" TESTS robot_files_Ur5eUrdf robot_files_Ur5eSidecar
                  robot_files_PumaUrdf robot_urdf_check)
