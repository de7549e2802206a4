# Command-line behaviour of auv-sim: exit codes, messages, no half-written files.
add_test(NAME cli_maneuver
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_maneuver_cli.sh $<TARGET_FILE:auv-sim>)
add_test(NAME cli_mission
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_mission_cli.sh $<TARGET_FILE:auv-sim>)
add_test(NAME cli_fw
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_fw_cli.sh $<TARGET_FILE:auv-fw>)
add_test(NAME cli_campaign
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_cli.sh $<TARGET_FILE:auv-sim>)
add_test(NAME cli_upload
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_upload_cli.sh $<TARGET_FILE:auv-sim>)
