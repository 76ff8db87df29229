# the simulator: pure renderer, ODE world, sensors, and the picket-sim server process
picket_add_parts(render world sensors server)
