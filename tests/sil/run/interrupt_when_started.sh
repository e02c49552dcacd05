#!/bin/sh
# interrupt_when_started.sh DIR PREFIX COMMAND [ARGS...]
#
# Start COMMAND in the background, wait until a file whose name starts with
# PREFIX appears in DIR (the run's own proof that it has begun, e.g. its
# first snapshot), then send it SIGINT and exit with its exit status. No
# guess of how long start-up takes: under load it may take long. The wait
# is bounded (10 minutes); a command that never shows the file is stopped
# with SIGKILL and the script exits 125. Used by check_interrupt.cmake.
set -u
dir=$1 prefix=$2
shift 2

"$@" &
pid=$!
tries=0
until ls "$dir" 2>/dev/null | grep -q "^$prefix"; do
	if ! kill -0 "$pid" 2>/dev/null; then
		wait "$pid"
		status=$?
		echo "interrupt_when_started: ended (exit $status) before" \
		     "$dir/$prefix* appeared" >&2
		exit 125
	fi
	tries=$((tries + 1))
	if [ "$tries" -gt 6000 ]; then
		kill -KILL "$pid"
		wait "$pid"
		echo "interrupt_when_started: no $dir/$prefix* after 10" \
		     "minutes" >&2
		exit 125
	fi
	sleep 0.1
done
kill -INT "$pid"
wait "$pid"
