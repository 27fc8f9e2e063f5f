#!/bin/sh
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Runs one test command. Reruns it (at most three times, after a pause that grows:
# refusals come in bursts, a CI run once saw three in a row within 10 s) only when it
# failed because the X server refused a connection: on the shared Xvfb of these
# machines about 1 in 100 new connections is refused (xdpyinfo in a loop: 2/100), and
# VTK's X window aborts the process then. That failure says nothing about the code
# under test; any other failure is reported at once, unchanged.
attempt=1
while :; do
  out=$("$@" 2>&1)
  rc=$?
  printf '%s\n' "$out"
  if [ "$rc" -eq 0 ] || [ "$attempt" -ge 4 ] ||
    ! printf '%s' "$out" | grep -q -e "bad X server connection" -e "cannot open display" -e "Can't open display" \
    -e "could not connect to display"; then
    exit "$rc"
  fi
  echo "[retry_on_x_refusal] the X server refused a connection (attempt $attempt): running the test again in $((5 * attempt)) s"
  sleep $((5 * attempt))
  attempt=$((attempt + 1))
done
