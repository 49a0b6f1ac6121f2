add_executable(undertow_cli main.cpp diagnose_command.cpp calibrate_command.cpp)
set_target_properties(undertow_cli PROPERTIES OUTPUT_NAME undertow)
target_link_libraries(undertow_cli PRIVATE undertow undertow_diagnose undertow_analysis undertow_currents_model
                      undertow_output undertow_model_file nlohmann_json::nlohmann_json)
add_dependencies(undertow_cli undertow_uniform undertow_vortex undertow_currents undertow_waves)
if(UNDERTOW_BUILD_TESTS)
  add_test(NAME cli_diagnose_needs_arguments COMMAND undertow_cli diagnose --config x.json)
  set_tests_properties(cli_diagnose_needs_arguments PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli_diagnose_refuses_unreadable_data
           COMMAND undertow_cli diagnose --config ${PROJECT_SOURCE_DIR}/examples/configs/vortex_default.json --data /nonexistent.csv)
  set_tests_properties(cli_diagnose_refuses_unreadable_data PROPERTIES WILL_FAIL TRUE)
endif()
if(UNDERTOW_BUILD_TESTS)
  # The wave-load loop on the command line: a small table from the full model,
  # diagnosed from the Froude-Krylov-only one, read back as JSON.
  add_test(NAME cli_diagnose_waves_names_the_added_mass
           COMMAND sh -c "$<TARGET_FILE:undertow_cli> synthesize-waves --config ${PROJECT_SOURCE_DIR}/examples/configs/waves_full_model.json --out cli_tank.csv --force --omegas 0.8,1.4,2.0,2.6 --headings 0,90,180 --seed 3 && $<TARGET_FILE:undertow_cli> diagnose --config ${PROJECT_SOURCE_DIR}/examples/configs/waves_fk_only_model.json --data cli_tank.csv --json > cli_tank.json && grep -q '\"effect\": \"diffraction_inertia\"' cli_tank.json")
  # The user's split: fitted on one table, judged on another of other headings.
  add_test(NAME cli_diagnose_waves_judged_on_a_heldout_file
           COMMAND sh -c "$<TARGET_FILE:undertow_cli> synthesize-waves --config ${PROJECT_SOURCE_DIR}/examples/configs/waves_full_model.json --out cli_fit.csv --force --omegas 0.8,1.4,2.0,2.6 --headings 0,90,180 --seed 5 && $<TARGET_FILE:undertow_cli> synthesize-waves --config ${PROJECT_SOURCE_DIR}/examples/configs/waves_full_model.json --out cli_heldout.csv --force --omegas 0.8,1.4,2.0,2.6 --headings 45,135 --seed 6 && $<TARGET_FILE:undertow_cli> diagnose --config ${PROJECT_SOURCE_DIR}/examples/configs/waves_fk_only_model.json --data cli_fit.csv --heldout cli_heldout.csv --json > cli_heldout.json && grep -q '\"heldout_file\": \"cli_heldout.csv\"' cli_heldout.json && grep -q '\"effect\": \"diffraction_inertia\"' cli_heldout.json")
  add_test(NAME cli_diagnose_takes_one_way_to_hold_out
           COMMAND sh -c "$<TARGET_FILE:undertow_cli> diagnose --config ${PROJECT_SOURCE_DIR}/examples/configs/vortex_default.json --data a.csv --holdout 0.2 --heldout b.csv 2>&1; echo exit-status=$?")
  set_tests_properties(cli_diagnose_takes_one_way_to_hold_out PROPERTIES
                       PASS_REGULAR_EXPRESSION "give one.*exit-status=2")
  add_test(NAME cli_diagnose_refuses_wave_data_for_a_current_model
           COMMAND sh -c "$<TARGET_FILE:undertow_cli> synthesize-waves --config ${PROJECT_SOURCE_DIR}/examples/configs/waves_full_model.json --out cli_tank2.csv --force --omegas 1 --headings 90 --speeds 0 && $<TARGET_FILE:undertow_cli> diagnose --config ${PROJECT_SOURCE_DIR}/examples/configs/vortex_default.json --data cli_tank2.csv 2>&1; echo exit-status=$?")
  # Refused with exit code 1 and the reason, not any failure on the way.
  set_tests_properties(cli_diagnose_refuses_wave_data_for_a_current_model PROPERTIES
                       PASS_REGULAR_EXPRESSION "wave-load data needs a waves plugin model.*exit-status=1")
endif()
if(UNDERTOW_BUILD_TESTS)
  # Text mode gives a NaN's reason, as --json's "message" does.
  add_test(NAME cli_eval_text_says_why_a_point_is_nan
           COMMAND undertow_cli eval uniform --at nan,0,-1 --at 0,0,-1)
  set_tests_properties(cli_eval_text_says_why_a_point_is_nan PROPERTIES
                       PASS_REGULAR_EXPRESSION "DISCARD: .*non-finite")
  # info names the interface 1.2 capabilities.
  add_test(NAME cli_info_waves_lists_its_capabilities COMMAND undertow_cli info waves)
  set_tests_properties(cli_info_waves_lists_its_capabilities PROPERTIES
                       PASS_REGULAR_EXPRESSION "wave-kinematics wave-transfer wave-radiation wave-impulse-response")
endif()
if(UNDERTOW_BUILD_TESTS)
  # Issue 18 item 15: a plugin path with a Latin-1 byte aborted `info --json`.
  add_test(NAME cli_info_json_survives_a_latin1_path
           COMMAND sh -c "d=$(printf '${CMAKE_CURRENT_BINARY_DIR}/caf\\351') && mkdir -p \"$d\" && cp ${UNDERTOW_PLUGIN_DIR}/libundertow_uniform.so \"$d/\" && $<TARGET_FILE:undertow_cli> info \"$d/libundertow_uniform.so\" --json | /usr/bin/python3 -c 'import json,sys; d=json.load(sys.stdin); assert d[\"id\"]==\"undertow.uniform\"'")
endif()

# Issue 18 item 22: a hold-out too small names both parts, not "too few samples".
if(UNDERTOW_BUILD_TESTS)
  add_test(NAME cli_diagnose_names_both_parts_of_a_bad_split
    COMMAND sh -c "$<TARGET_FILE:undertow_cli> diagnose --config ${PROJECT_SOURCE_DIR}/examples/configs/vortex_default.json --data ${PROJECT_SOURCE_DIR}/../shared/data/noaa_s08010_adcp.json --holdout 1e-9 --quiet 2>&1 | grep -q '18890 to fit and 0 held out (the last 1e-09 of them)'")
endif()
if(UNDERTOW_BUILD_TESTS)
  # Issue 28: --robust on the NOAA station. Reweighting sets aside the
  # record's weather and bad pings; on the held-out part the tide it fits
  # does better than least squares (0.1346 m/s, the classical answer's).
  add_test(NAME cli_diagnose_robust_tide_on_the_noaa_station
    COMMAND sh -c "$<TARGET_FILE:undertow_cli> diagnose --config ${PROJECT_SOURCE_DIR}/examples/configs/vortex_default.json --data ${PROJECT_SOURCE_DIR}/../shared/data/noaa_s08010_adcp.json --robust --quiet --json > cli_robust.json && /usr/bin/python3 -c \"import json; r=json.load(open('cli_robust.json')); fit = r['causes'][0]['parameters']['fit']; assert r['causes'][0]['effect'] == 'tide' and fit['method'].startswith('robust') and fit['iterations'] > 1, fit; assert r['heldout_rms_after'] < 0.1335, r['heldout_rms_after']; assert r['classical_harmonic_analysis']['parameters']['fit']['method'].startswith('robust')\"")
endif()
if(UNDERTOW_BUILD_TESTS)
  # Issue 29: the vortex statistics fitted to the RTOFS grid, as a configuration
  # the vortex plugin loads; the fitted mean speed is the grid's, the
  # correlation length within the fit's grid of core scales (10^(1/12) apart).
  add_test(NAME cli_calibrate_fits_the_vortex_field_to_a_grid
    COMMAND sh -c "$<TARGET_FILE:undertow_cli> calibrate --data ${PROJECT_SOURCE_DIR}/../shared/data/rtofs_global_wa_coast.nc --out cli_vortex.json --force --json > cli_calibrate.json && /usr/bin/python3 -c \"import json; r=json.load(open('cli_calibrate.json')); t, a = r['target'], r['vortex_after']; assert abs(a['mean_speed_m_s']/t['mean_speed_m_s']-1) < 0.02, r; assert abs(a['correlation_length_m']/t['correlation_length_m']-1) < 0.25, r\" && $<TARGET_FILE:undertow_cli> eval vortex --config cli_vortex.json --at 0,0,-1")
endif()
