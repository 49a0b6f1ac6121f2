# mesh2forces: a mesh in, wave loads and figures out (docs/waves.md).
add_executable(mesh2forces main.cpp against_database.cpp sdf_export.cpp)
target_link_libraries(mesh2forces PRIVATE undertow_waves_model undertow_output nlohmann_json::nlohmann_json)
if(UNDERTOW_BUILD_FIGURES)
  target_sources(mesh2forces PRIVATE wave_figures.cpp)
  target_link_libraries(mesh2forces PRIVATE undertow_render)
  target_compile_definitions(mesh2forces PRIVATE UNDERTOW_WITH_FIGURES)
endif()

if(UNDERTOW_BUILD_TESTS)
  add_test(NAME mesh2forces_help COMMAND mesh2forces --help)
  add_test(NAME mesh2forces_bad_usage COMMAND mesh2forces builtin:remus100 --omega -1)
  set_tests_properties(mesh2forces_bad_usage PROPERTIES WILL_FAIL TRUE)
  # Issue 18 items 8 and 12: each is refused with usage status 2, none is
  # taken as it is, wrapped or truncated (a crash or a hang would not give 2).
  add_test(NAME mesh2forces_refuses_out_of_range_arguments
           COMMAND sh -c "for a in '--sweep 0.3:5:100000000' '--sweep 0.3:5:4294967298' '--speed 1e300' '--depth 1e-300' '--omega 1e-300' '--amplitude -1' '--strips 2.9'; do timeout 20 $<TARGET_FILE:mesh2forces> builtin:remus100 $a --quiet >/dev/null 2>&1; s=$?; [ $s -eq 2 ] || { echo \"$a gave exit $s\"; exit 1; }; done")
  add_test(NAME mesh2forces_missing_mesh COMMAND mesh2forces /nonexistent/hull.stl)
  set_tests_properties(mesh2forces_missing_mesh PROPERTIES WILL_FAIL TRUE)
  # A run whose JSON (`j`) the Python `check` holds; where figures are built
  # (not in the sanitized builds) the run also writes them, and
  # `figure_check` holds them too.
  function(mesh2forces_json_test name run check figure_check)
    if(UNDERTOW_BUILD_FIGURES)
      add_test(NAME ${name}
               COMMAND sh -c "$<TARGET_FILE:mesh2forces> ${run} --json --quiet --force --figures ${CMAKE_BINARY_DIR}/test-figures/${name} | /usr/bin/python3 -c \"import json,sys,os; j=json.load(sys.stdin); ${check}; ${figure_check}\"")
    else()
      add_test(NAME ${name}
               COMMAND sh -c "$<TARGET_FILE:mesh2forces> ${run} --json --quiet | /usr/bin/python3 -c \"import json,sys,os; j=json.load(sys.stdin); ${check}\"")
    endif()
  endfunction()
  # The JSON a program reads: one object per mode with every term.
  mesh2forces_json_test(mesh2forces_json
    "builtin:remus100 --sweep 0.5:4:8 --speed 1.5 --heading 135"
    "m=j['sweep'][3]['modes']; assert [x['mode'] for x in m]==['surge','sway','heave','roll','pitch','yaw']; assert all(k in m[2] for k in ('froude_krylov','diffraction','fins','total')); assert m[2]['fins']['amplitude']>0"
    "assert all(os.path.getsize(f)>10000 for f in j['figures']) and len(j['figures'])==7")
  # --against: the REMUS hull's strips against the shared Capytaine file,
  # every term and mode summarised, the total heave near the BEM's; with
  # --compare, strips alone beside it; the ratio and phase figure.
  mesh2forces_json_test(mesh2forces_against_database
    "builtin:remus100_hull --against ${PROJECT_SOURCE_DIR}/../shared/bem/remus_d2_capytaine.nc --compare"
    "d=j['against']; s={(x['term'],x['mode']):x for x in d['summary']}; assert len(d['points'])==30 and len(d['radiation'])==6; h=s[('total','heave')]; assert abs(h['median_ratio']-1)<0.03, h; assert ('diffraction','surge') in s; c={(x['term'],x['mode']):x for x in j['against_compared']['summary']}; assert c[('total','pitch')]['worst_ratio']<0.1"
    "f=[x for x in j['figures'] if x.endswith('against_database.png')]; assert len(f)==1 and os.path.getsize(f[0])>50000")
  # Issue 29: a sphere held against the REMUS's database printed a heave
  # ratio of 0.102 and no warning. Refused with both volumes; --force runs it.
  set(_remus_db ${PROJECT_SOURCE_DIR}/../shared/bem/remus_d2_capytaine.nc)
  add_test(NAME mesh2forces_against_refuses_another_body
           COMMAND bash -c "out=$($<TARGET_FILE:mesh2forces> builtin:sphere --against ${_remus_db} --quiet 2>&1); s=$?; [ $s -eq 1 ] && [[ $out == *\"not the database's body; give --force\"* ]] && [[ $out == *'(ratio '* ]] && $<TARGET_FILE:mesh2forces> builtin:sphere --against ${_remus_db} --quiet --force --json | grep -q 'volume is'")
  # ... and a database configuration computed the default mesh's strips.
  add_test(NAME mesh2forces_refuses_a_database_configuration
           COMMAND bash -c "out=$($<TARGET_FILE:mesh2forces> --config ${PROJECT_SOURCE_DIR}/examples/configs/waves_database.json --quiet 2>&1); [ $? -eq 1 ] && [[ $out == *'a database model'*'undertow eval waves'* ]]")
  add_test(NAME mesh2forces_real_mesh_rexrov
           COMMAND sh -c "$<TARGET_FILE:mesh2forces> ${PROJECT_SOURCE_DIR}/../shared/meshes/rexrov_no_props.stl --submergence 10 --json --quiet | grep -q 'not slender'")
endif()
