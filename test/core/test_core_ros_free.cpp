// The core library must stay ROS-free: no ROS or message header in src/core or include/ibmfem/core.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

TEST(Architecture, CoreLibraryIncludesNoRosHeader) {
  const std::string cmd = std::string("bash ") + IBMFEM_SOURCE_DIR + "/scripts/check_core_ros_free.sh";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}
