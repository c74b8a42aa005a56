# Nodes of one body's solid (published on solid_state). For an elastic body: the FEM mesh nodes;
# for a rigid body: its surface polygon nodes, with empty displacements (elastic = false).
std_msgs/Header header      # stamp = simulated time
float64 sim_time            # [s]
string body
bool elastic
float64[] x                 # current node positions [m]
float64[] y
float64[] dx                # displacement from the rest mesh [m] (elastic only)
float64[] dy
float64[] vx                # node velocities [m/s]
float64[] vy
uint32[] triangles          # 3 node indices per triangle (elastic only)
float64[] von_mises         # per triangle [Pa] (elastic only)
