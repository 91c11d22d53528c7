// camera_mount_urdf URDF [MOUNT_YAML]: prints the URDF with its camera_joint set from a
// hand-eye calibration file (no file: the URDF as it is), for robot_description:
//   <param name="robot_description" command="$(find vpp_world)/..../camera_mount_urdf U M"/>
#include <cstdio>
#include <iostream>

#include "vpp_world/camera_mount.h"
#include "vpp_world/config_error.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: camera_mount_urdf URDF [MOUNT_YAML]\n");
    return 2;
  }
  try {
    std::cout << vpp_world::urdfWithCameraMount(argv[1], argc == 3 ? argv[2] : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "camera_mount_urdf: %s\n", e.what());
    return 1;
  }
  return 0;
}
