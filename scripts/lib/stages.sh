# Stage timing for the setup, demo and test scripts: `stage NAME` closes the
# previous stage and opens the next; the table prints when the script ends,
# whether it passed or failed, so a slow or broken stage is easy to find.
_stage_names=()
_stage_secs=()
_stage_name=""
_stage_start=$SECONDS
_script_start=$SECONDS

_stage_close() {
  if [[ -n $_stage_name ]]; then
    _stage_names+=("$_stage_name")
    _stage_secs+=($((SECONDS - _stage_start)))
    echo "== stage '$_stage_name' took $((SECONDS - _stage_start)) s" >&2
  fi
  _stage_name=""
}

stage() {
  _stage_close
  _stage_name=$1
  _stage_start=$SECONDS
  echo "== stage '$1' (at $((SECONDS - _script_start)) s)" >&2
}

_stage_report() {
  local rc=$?
  _stage_close
  echo "== stage times (s):" >&2
  local i
  for i in "${!_stage_names[@]}"; do
    printf '   %6d  %s\n' "${_stage_secs[$i]}" "${_stage_names[$i]}" >&2
  done
  printf '   %6d  total%s\n' $((SECONDS - _script_start)) "$( ((rc)) && echo " (failed, exit $rc)")" >&2
}
trap _stage_report EXIT
