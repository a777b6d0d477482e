#!/usr/bin/env bash
# xvfb-run -a COMMAND...: run once more when ParaView could not reach the X server that
# xvfb-run started, or the X server refused its GL context (GLXBadContext; both seen
# when another X server was starting or running beside it); every other failure is the
# test's own and is reported as it is.
#   Testing/ParaView/xvfb_retry.sh XVFB_RUN COMMAND...
set -u
xvfb=$1
shift
out=$(mktemp)
for attempt in 1 2; do
  "$xvfb" -a "$@" >"$out" 2>&1
  rc=$?
  if [ "$rc" -ne 0 ] && [ "$attempt" -eq 1 ] && grep -q -e "bad X server connection" -e "GLXBadContext" "$out"; then
    echo "xvfb_retry: the X server was not reached or refused a GL context; running once more"
    continue
  fi
  cat "$out"
  rm -f "$out"
  exit "$rc"
done
