# Sourced by the build and test scripts. Debian's ROS 1 tools need Debian's python3 (with catkin_pkg),
# not a pyenv or venv interpreter that may come first in PATH.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
unset PYTHONHOME PYENV_VERSION VIRTUAL_ENV
IBMFEM_SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The catkin workspace lives outside the checkout: its src/ibmfem links back to the checkout, and a
# workspace inside it would make that link a loop that rospack/roslaunch crawl forever.
IBMFEM_WS="${IBMFEM_WS:-$HOME/ibmfem_ws}"
export IBMFEM_SRC IBMFEM_WS
