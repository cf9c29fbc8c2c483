#!/usr/bin/env bash
# station_cli.sh — the station programs as a person or a trainer's script uses them,
# against a realtime shipsim-server of their own: what they print and their exit status.
#
#   station_cli.sh helm       BUILD DOMAIN  shipsim-helm: one-shot orders, the line protocol,
#                                           control taken and refused, a silent server
#                                           (SIGSTOP) and its return, the ncurses console
#                                           under a pseudo-terminal (script -qc)
#   station_cli.sh instructor BUILD DOMAIN  shipsim-instructor: every verb answered (0) or
#                                           refused (1), bad usage (2), no server (1),
#                                           time scale 4 runs 3..5 times faster than the
#                                           wall clock (measured on the server's own
#                                           status), grant / revoke, stations, watch
#   station_cli.sh flood      BUILD DOMAIN  a station without control writes HelmCommand at
#                                           10 kHz for 3 s (tests/flood_probe): the clock
#                                           keeps ticking, rate_limited refusals grow, the
#                                           rudder order does not move; then 600
#                                           invented station ids kept alive while a
#                                           real helm joins and is obeyed
#
# BUILD is the build directory. Exit status 0 = the test passed.
set -u
mode=${1:-}
build=${2:-}
bin=$build/bin
domain=${3:-}
server_pid=     # timeout(1), which runs the server
server_child=   # the server itself (to stop and continue it)
work=$(mktemp -d "${TMPDIR:-/tmp}/shipsim-station-cli.XXXXXX")
failures=0

cleanup() {
  if [ -n "$server_pid" ]; then
    [ -n "$server_child" ] && kill -CONT "$server_child" 2>/dev/null
    kill -TERM "$server_pid" 2>/dev/null
    wait "$server_pid" 2>/dev/null
  fi
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

check() { # check DESCRIPTION COMMAND...: the command must succeed
  local what=$1
  shift
  if "$@"; then
    echo "ok    $what"
  else
    echo "FAIL  $what"
    failures=$((failures + 1))
  fi
}

# run EXPECTED_STATUS OUTFILE PROGRAM ARGS...: run it (bounded), keep stdout+stderr
run() {
  local expected=$1 out=$2
  shift 2
  timeout 60 "$@" >"$out" 2>&1
  local status=$?
  echo "      \$ ${*#"$bin/"} -> $status"
  sed 's/^/        /' "$out"
  [ "$status" -eq "$expected" ]
}

has() { grep -qF -- "$2" "$1"; }

start_server() {
  timeout --kill-after=5 300 "$bin/shipsim-server" --domain "$domain" --quiet --duration 200 \
    "$@" &
  server_pid=$!
  sleep 0.5
  server_child=$(pgrep -P "$server_pid" -x shipsim-server)
}

# ---- shipsim-helm ----------------------------------------------------------------------
helm_tests() {
  local h="$bin/shipsim-helm" o=$work/out
  check "no server: exit 1 and says so" run 1 "$o" "$h" --domain "$domain" --wait 1 --rudder-deg 5
  check "... with a clear message" has "$o" "no shipsim server"
  check "bad usage: exit 2" run 2 "$o" "$h" --rudder-deg ten
  check "a limit without a heading: exit 2" run 2 "$o" "$h" --rot-limit-deg-min 20
  check "an unknown option: exit 2" run 2 "$o" "$h" --rudder
  start_server
  check "one-shot rudder order: applied, exit 0" run 0 "$o" "$h" --domain "$domain" --rudder-deg 10
  check "... the server's answer printed" has "$o" "ok #2 applied: rudder order 10.0 deg"
  check "a fixed station id can give the next one-shot at once" \
    run 0 "$o" "$h" --domain "$domain" --station fixed --telegraph 4
  check "... and again" run 0 "$o" "$h" --domain "$domain" --station fixed --rudder-deg 5
  check "beyond the rudder's stops: refused, exit 1" run 1 "$o" "$h" --domain "$domain" --rudder-deg 40
  check "... with the reason" has "$o" "refused #2 out_of_range rudder_order"
  check "a telegraph step the table lacks: exit 1" run 1 "$o" "$h" --domain "$domain" --telegraph 9
  check "autopilot with limits, and the engine, in one order" \
    run 0 "$o" "$h" --domain "$domain" --heading-deg 90 --rot-limit-deg-min 20 --rudder-limit-deg 15 --telegraph 3
  check "... all of it applied" has "$o" "autopilot heading 90.0 deg, rate of turn limit 0.33 deg/s, rudder limit 15.0 deg, main engine 70 rpm"
  check "bumpless into follow-up from the autopilot" run 0 "$o" "$h" --domain "$domain" --mode fu

  # a second console holds steering: a one-shot may not take it
  (printf 'take steering\nwait 4\nstatus\n' | "$h" --domain "$domain" --station holder >"$work/holder" 2>&1) &
  local holder=$!
  sleep 2
  check "steering held by another console: refused, exit 1" run 1 "$o" "$h" --domain "$domain" --rudder-deg 3
  check "... it says who holds it" has "$o" "held by station 'holder'"
  wait "$holder"
  check "the holder's session went through" has "$work/holder" "control=steering"

  # the line protocol
  printf 'status\nrudder 5\nwait 0.5\nstatus\nmode nfu\ntiller stbd\nwait 0.5\ntiller hold\nmode ap\nheading 100 30\nrelease\nquit\n' >"$work/lines"
  check "a line session: exit 0" run 0 "$o" "$h" --domain "$domain" --stdin --station lines <"$work/lines"
  check "... one answer per line" has "$o" "ok #2 applied: rudder order 5.0 deg"
  check "... status after the order" has "$o" "rudder=+5.00/"
  check "... non-follow-up" has "$o" "non-follow-up tiller +1"
  check "... autopilot with its ROT limit in deg/min" has "$o" "autopilot heading 100.0 deg, rate of turn limit 0.50 deg/s"
  check "... released at the end" has "$o" "released by lines"
  printf 'rudder 2\nsteer left\nrudder 50\nquit\n' >"$work/lines"
  check "a line not understood: exit 2" run 2 "$o" "$h" --domain "$domain" --stdin <"$work/lines"
  check "... and says why" has "$o" "error: unknown order 'steer'"
  check "... a refusal is answered too" has "$o" "refused #3 out_of_range rudder_order"

  # leaving lets go of a held non-follow-up tiller first (the rudder stops where it is)
  printf 'take steering\nmode nfu\ntiller stbd\nwait 0.5\nquit\n' >"$work/lines"
  check "quit with the tiller held: exit 0" run 0 "$o" "$h" --domain "$domain" --stdin --station nfu <"$work/lines"
  check "... it lets go of the tiller before it leaves" \
    has "$o" "ok quit (let go of the tiller first: ok #4 applied: non-follow-up tiller +0)"
  check "one-shot --tiller stbd: exit 0" run 0 "$o" "$h" --domain "$domain" --tiller stbd
  check "... lets go of the tiller at the end of the run" \
    has "$o" "let go of the tiller: ok #3 applied: non-follow-up tiller +0"

  # a refused autopilot limit does not stick in the helm and spoil the next orders
  printf 'take steering\nmode ap\nrot-limit 400\nrudder-limit 20\nheading 80\nquit\n' >"$work/lines"
  check "a refused limit: exit 1" run 1 "$o" "$h" --domain "$domain" --stdin --station limits <"$work/lines"
  check "... the limit beyond 5 deg/s is refused" has "$o" "refused #3 out_of_range rot_limit"
  check "... the next limit is applied" has "$o" "rudder limit 20.0 deg"
  check "... and so is the next heading" has "$o" "ok #5 applied: autopilot heading 80.0 deg"
  check "... only the one refusal" test "$(grep -c refused "$o")" -eq 1

  # the instructor resets the session: the line session re-takes its orders (follow-up
  # again, not its old autopilot), also for steering that it holds
  (sleep 2.5; "$bin/shipsim-instructor" --domain "$domain" reset >/dev/null 2>&1) &
  local resetter=$!
  printf 'take steering\nheading 80\nwait 4\nrot-limit 20\nstatus\nquit\n' >"$work/lines"
  check "after a reset: exit 1" run 1 "$o" "$h" --domain "$domain" --stdin --station reset-lines <"$work/lines"
  wait "$resetter"
  check "... the helm knows the autopilot is off" \
    has "$o" "error: the autopilot's limits are set in autopilot mode (a)"
  check "... and its status says follow-up" has "$o" "mode=fu"

  # the server goes silent (stopped) and comes back: the console says so, keeps its
  # orders and goes on without a restart
  {
    echo "rudder -7"
    sleep 1
    kill -STOP "$server_child"
    sleep 1.5
    echo "status"
    sleep 0.3
    kill -CONT "$server_child"
    sleep 1.5
    echo "status"
    echo "quit"
  } | timeout 30 "$h" --domain "$domain" --stdin --station silent-test >"$o" 2>&1
  echo "      silent server session:"
  sed 's/^/        /' "$o"
  check "a silent server is reported" grep -q "SERVER-SILENT" "$o"
  check "it came back: a status without SERVER-SILENT, orders kept" \
    sh -c "grep 'status t=' '$o' | tail -n 1 | grep -v SERVER-SILENT | grep -q 'rudder=-7.00'"

  # the ncurses console under a pseudo-terminal: take control, two degrees to starboard,
  # five more, quit (xterm's application cursor keys: ESC O C). It starts from the order
  # in force (bumpless): 3 + 1 + 1 + 5 = 10 deg.
  run 0 "$o" "$h" --domain "$domain" --rudder-deg 3 >/dev/null
  {
    sleep 2.5
    printf 'c'
    sleep 1
    printf '\033OC'
    sleep 0.3
    printf '\033OC'
    sleep 0.3
    printf ']'
    sleep 1
    printf 'q'
  } | TERM=xterm timeout 30 script -qefc "stty rows 30 cols 110; $h --domain $domain --station tty" "$work/tty" >/dev/null 2>&1
  local status=$?
  echo "      console under script(1) -> $status"
  check "the console starts and quits with exit 0" test "$status" -eq 0
  check "it drew the console" grep -q "shipsim-helm" "$work/tty"
  printf 'status\nquit\n' >"$work/lines"
  run 0 "$o" "$h" --domain "$domain" --stdin <"$work/lines" >/dev/null
  check "its keys ordered 1 + 1 + 5 deg more than the 3 in force" has "$o" "rudder=+10.00/"

  # bumpless after a reset: the console holding steering orders 0 + 2 deg, the instructor
  # resets (the rudder order goes back to the scenario's 0), one key press is 1 deg, not 3
  run 0 "$o" "$h" --domain "$domain" --rudder-deg 0 >/dev/null
  {
    sleep 2.5
    printf 'c'
    sleep 1
    printf '\033OC'
    sleep 0.3
    printf '\033OC'
    sleep 1
    "$bin/shipsim-instructor" --domain "$domain" reset >/dev/null 2>&1
    sleep 1.5
    printf '\033OC'
    sleep 1
    printf 'q'
  } | TERM=xterm timeout 30 script -qefc "stty rows 30 cols 110; $h --domain $domain --station tty2" "$work/tty" >/dev/null 2>&1
  status=$?
  echo "      console with a reset under script(1) -> $status"
  check "the console with a reset quits with exit 0" test "$status" -eq 0
  printf 'status\nquit\n' >"$work/lines"
  run 0 "$o" "$h" --domain "$domain" --stdin <"$work/lines" >/dev/null
  check "after the reset one key ordered 1 deg more than the 0 in force" has "$o" "rudder=+1.00/"
}

# ---- shipsim-instructor ----------------------------------------------------------------
# The server's own clocks: "sim wall" from one SimulationStatus, via watch --once.
clocks() {
  "$bin/shipsim-instructor" --domain "$domain" watch --once 2>/dev/null |
    sed -n 's/.*time \([0-9]*\):\([0-9]*\):\([0-9.]*\) (step.*server up \([0-9.]*\) s.*/\1 \2 \3 \4/p' |
    awk '{ printf "%.3f %.3f\n", $1 * 3600 + $2 * 60 + $3, $4 }'
}

instructor_tests() {
  local i="$bin/shipsim-instructor" o=$work/out
  check "no server: exit 1" run 1 "$o" "$i" --domain "$domain" --wait 1 pause
  check "... and says so" has "$o" "no shipsim server on domain $domain"
  check "an unknown verb: exit 2" run 2 "$o" "$i" frobnicate
  check "a bad argument: exit 2" run 2 "$o" "$i" step 0
  check "a missing argument: exit 2" run 2 "$o" "$i" wind 10
  start_server
  check "pause: ACK, exit 0" run 0 "$o" "$i" --domain "$domain" pause
  check "... answered" has "$o" "pause: ACK applied: paused at"
  check "step 5 while paused" run 0 "$o" "$i" --domain "$domain" step 5
  check "resume" run 0 "$o" "$i" --domain "$domain" resume
  check "step while running: refused, exit 1" run 1 "$o" "$i" --domain "$domain" step
  check "... wrong_state" has "$o" "REFUSED wrong_state"
  check "wind 25 kn from 300 over 10 s" run 0 "$o" "$i" --domain "$domain" wind 25kn 300 10
  check "current" run 0 "$o" "$i" --domain "$domain" current 1.2 90
  check "sea: a JONSWAP sea of 2 m, 8 s from 270 deg, exit 0" \
    run 0 "$o" "$i" --domain "$domain" sea 2 8 270
  check "... applied" has "$o" "sea: ACK applied: environment changing over 0 s"
  check "... one sea system" has "$o" "1 sea system(s)"
  check "fault inject rudder_jam 0" run 0 "$o" "$i" --domain "$domain" fault inject rudder_jam 0
  check "... named in the answer" has "$o" "jammed at"
  check "fault inject gnss_dropout 0 (kept for the sensor models)" \
    run 0 "$o" "$i" --domain "$domain" fault inject gnss_dropout 0
  check "fault clear rudder_jam 0" run 0 "$o" "$i" --domain "$domain" fault clear rudder_jam 0
  check "clearing it again: refused, exit 1" run 1 "$o" "$i" --domain "$domain" fault clear rudder_jam 0
  check "a rudder the ship lacks: exit 1" run 1 "$o" "$i" --domain "$domain" fault inject rudder_jam 4

  # control: a helm console is there; the instructor grants, revokes, overrides
  (printf 'wait 8\n' | "$bin/shipsim-helm" --domain "$domain" --station trainee >/dev/null 2>&1) &
  local trainee=$!
  sleep 1.5
  check "grant steering to the trainee" run 0 "$o" "$i" --domain "$domain" grant steering trainee
  check "stations lists it with what it holds" run 0 "$o" "$i" --domain "$domain" stations
  check "... role and holding" sh -c "grep trainee '$o' | grep helm | grep -q steering"
  check "grant to a stranger: exit 1" run 1 "$o" "$i" --domain "$domain" grant steering nobody-here
  check "revoke steering" run 0 "$o" "$i" --domain "$domain" revoke steering
  check "override all" run 0 "$o" "$i" --domain "$domain" override all
  wait "$trainee"
  # --hold: the instructor keeps steering; a helm cannot take it until Ctrl-C gives it back
  "$i" --domain "$domain" override steering --hold >"$work/hold" 2>&1 &
  local holder=$!
  sleep 2
  check "override steering --hold: holding" has "$work/hold" "holding steering of"
  check "a helm cannot take the held steering: exit 1" \
    run 1 "$o" "$bin/shipsim-helm" --domain "$domain" --rudder-deg 3
  kill -INT "$holder"
  check "Ctrl-C gives it back: exit 0" wait "$holder"
  check "... said so" has "$work/hold" "giving back steering"
  check "then the helm takes it" run 0 "$o" "$bin/shipsim-helm" --domain "$domain" --rudder-deg 3
  check "--hold goes with override only: exit 2" run 2 "$o" "$i" --domain "$domain" revoke steering --hold

  # time scale 4: four times faster than the wall clock, measured on the server's own
  # clocks (sim time and wall time of its status samples), over about 4 s of wall time
  check "time-scale 4" run 0 "$o" "$i" --domain "$domain" time-scale 4
  sleep 1.2
  local first second
  first=$(clocks)
  sleep 4
  second=$(clocks)
  local ratio
  ratio=$(printf '%s %s\n' "$first" "$second" |
          awk '{ d = $4 - $2; if (d > 0) printf "%.3f", ($3 - $1) / d; else print "nan" }')
  echo "      sim/wall at time scale 4: ${ratio} (from '$first' and '$second')"
  check "time scale 4 runs 3..5 times faster than the wall clock" \
    awk -v r="$ratio" 'BEGIN { exit !(r >= 3 && r <= 5) }'
  check "time-scale 1" run 0 "$o" "$i" --domain "$domain" time-scale 1

  check "load a scenario that does not exist: exit 1" run 1 "$o" "$i" --domain "$domain" load no-such-exercise
  check "load a broken one: exit 1 with its file:line" run 1 "$o" "$i" --domain "$domain" load broken
  check "... the diagnostic" has "$o" "broken.yaml:8: field 'rates.tick_hz'"
  check "watch --once: still the default exercise" run 0 "$o" "$i" --domain "$domain" watch --once
  check "... named" has "$o" "session 'default'"
  check "load exercise" run 0 "$o" "$i" --domain "$domain" load exercise
  check "... loaded" has "$o" "scenario 'exercise' loaded: 2 vessel(s)"
  check "watch --once shows it" run 0 "$o" "$i" --domain "$domain" watch --once
  check "... the new session" has "$o" "session 'exercise'"
  check "reset" run 0 "$o" "$i" --domain "$domain" reset
}

flood_tests() {
  start_server
  check "a 10 kHz flood: the clock ticks on, refusals counted, state unharmed" \
    run 0 "$work/out" "$build/tests/flood_probe" --domain "$domain" --rate 10000 --seconds 3 --check
  check "the server still takes a good order afterwards" \
    run 0 "$work/out" "$bin/shipsim-helm" --domain "$domain" --rudder-deg 4
  # A process that keeps 600 invented station ids alive (heartbeats and commands, renewed
  # every second): the clock ticks on, the refusals are counted, and a real console that
  # joins meanwhile is taken in and obeyed (a reader instance limit once locked it out).
  "$build/tests/flood_probe" --domain "$domain" --keys 600 --seconds 8 --check \
    >"$work/keys" 2>&1 &
  local keys_pid=$!
  sleep 3
  check "a console joins while 600 invented station ids are kept alive" \
    run 0 "$work/out" "$bin/shipsim-helm" --domain "$domain" --rudder-deg 6
  check "... and the flood of keys leaves the clock and the ship alone" wait "$keys_pid"
  cat "$work/keys"
}

case "$mode" in
helm) helm_tests ;;
instructor) instructor_tests ;;
flood) flood_tests ;;
*) echo "usage: station_cli.sh helm|instructor|flood BUILD DOMAIN" >&2; exit 2 ;;
esac
echo "station_cli $mode: $failures failure(s)"
[ "$failures" -eq 0 ]
