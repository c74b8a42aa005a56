# Force coefficients of one body after a step (published on coefficients). Per unit span;
# Cd = Fx / (1/2 rho U^2 L), Cl = Fy / (1/2 rho U^2 L), Cm nose-up positive (see surface_forces.h).
std_msgs/Header header      # stamp = simulated time, frame_id = the fixed frame
float64 sim_time            # simulated time [s]
string body                 # body name from the scene
float64 cl                  # lift coefficient [-]
float64 cd                  # drag coefficient [-]
float64 cm                  # moment coefficient about the body's moment centre [-]
float64 cl_pressure         # pressure part of cl [-]
float64 cl_viscous          # viscous part of cl [-]
float64 cd_pressure         # pressure part of cd [-]
float64 cd_viscous          # viscous part of cd [-]
float64 inflow_speed        # inflow speed U0 now [m/s] (0 when the scene has no inflow side)
# Displacements of the tracked points [m]; [0] is the trailing edge. Empty for a rigid body.
float64[] tracked_dx
float64[] tracked_dy
