#!/usr/bin/env bash
# Fails if any file of the core library includes a ROS header.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
hits=$(grep -rnE '#include *[<"](ros|rosbag|dynamic_reconfigure|std_msgs|geometry_msgs|sensor_msgs|visualization_msgs|rosgraph_msgs|ibmfem/(msg|ros)/|ibmfem/[A-Z])' src/core include/ibmfem/core || true)
if [[ -n "$hits" ]]; then echo "ROS headers in the core library:"; echo "$hits"; exit 1; fi
echo "core library is ROS-free"
