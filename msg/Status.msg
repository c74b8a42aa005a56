# Progress and health of a running simulation (published on ~status).
std_msgs/Header header      # stamp = simulated time
uint64 step                 # completed time steps
float64 sim_time            # simulated time [s]
float64 wall_time           # wall-clock seconds since the run started [s]
float64 realtime_factor     # simulated seconds per wall second [-]
float64 cfl                 # max |u| dt / dx over the grid [-]
float64 max_divergence      # max |div u| dt after projection [-]
uint32 coupling_iterations  # FSI sub-iterations in the last step (1 for explicit coupling)
uint8 RUNNING=0
uint8 PAUSED=1
uint8 FINISHED=2
uint8 DIVERGED=3
uint8 state
string cause                # why the run stopped, when state is DIVERGED
