# The simulated robot only: its world (the target plane) is the world plugin sim_plane.
mint_add_plugin(sim_kuka KIND robot SOURCES sim_kuka.cpp)
