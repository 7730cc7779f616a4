mint_add_plugin(kuka_rsi KIND robot
  SOURCES kuka_rsi.cpp rsi_settings.cpp
  LIBRARIES mint_rsi_codec mint_rsi_udp
  LIVE_LAYOUT live_layout.json)  # its panels in the live view (docs/live.md)

# The controller simulator, `mint rsi-sim` (and mint_rsi_sim, its logic, for in-process tests).
add_subdirectory(rsi_sim)
