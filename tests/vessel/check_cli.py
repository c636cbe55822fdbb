#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Command-line tests of vessel-turn and vessel-track: JSON output, and bad input named in the message with a non-zero exit.
import json, os, subprocess, sys

turn, track, writer = [a if os.path.dirname(a) else os.path.join(".", a) for a in sys.argv[1:4]]
failures = 0

def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)

def expect(cond, msg):
    global failures
    if not cond:
        failures += 1
        print("FAIL", msg)

# turning test JSON (KVLCC2, the published 3.1-3.3 L within 10 %)
r = run([turn, "--ship", "kvlcc2", "--json"])
expect(r.returncode == 0, "vessel-turn --json exit %d: %s" % (r.returncode, r.stderr))
j = json.loads(r.stdout) if r.returncode == 0 else {}
for k in ["advance_m", "transfer_m", "tactical_diameter_m", "t90_s", "t180_s", "steady_yaw_rate_deg_s", "speed_loss"]:
    expect(k in j and j[k] is not None, "vessel-turn --json lacks %s" % k)
if j:
    expect(abs(j["advance_m"] / 320 - 3.2) < 0.32 and abs(j["tactical_diameter_m"] / 320 - 3.2) < 0.32, "KVLCC2 advance/tactical %s/%s" % (j["advance_m"], j["tactical_diameter_m"]))
# zig-zag JSON and the container ship given by particulars
r = run([turn, "--length", "230", "--beam", "32.2", "--draft", "10.8", "--cb", "0.651", "--speed", "7.46", "--rudder-rate", "2.32", "--zigzag", "10", "--json"])
expect(r.returncode == 0 and "first_overshoot_deg" in json.loads(r.stdout or "{}"), "container zig-zag: %s" % r.stderr)
# current: the IMO estimate is printed beside the imposed current
r = run([turn, "--ship", "kvlcc2", "--current", "-0.5", "--json"])
j = json.loads(r.stdout or "{}")
expect(abs(j.get("current_estimated_along_m_s", 9) + 0.5) < 0.02, "IMO current estimate %s" % j.get("current_estimated_along_m_s"))
r = run([turn, "--ship", "kvlcc2", "--speed", "6", "--over-ground", "--current", "-0.5", "--json"])
j = json.loads(r.stdout or "{}")
expect(abs(j.get("speed_water_m_s", 0) - 6.5) < 1e-9 and abs(j.get("speed_ground_m_s", 0) - 6.0) < 1e-9, "--over-ground speeds %s / %s" % (j.get("speed_water_m_s"), j.get("speed_ground_m_s")))

# bad input: a message naming the problem and a non-zero exit
bad = [
    ([turn, "--loa", "45"], "LOA 45"),
    ([turn, "--loa", "250"], "LOA 250"),
    ([turn, "--length", "100", "--beam", "nan"], "--beam"),
    ([turn, "--length", "100", "--draft", "-3"], "draught"),
    ([turn, "--ship", "frigate"], "frigate"),
    ([turn, "--hull", "foo"], "foo"),
    ([turn, "--zigzag", "15"], "--zigzag"),
]
for cmd, word in bad:
    r = run(cmd)
    expect(r.returncode != 0 and word in r.stderr, "%s: exit %d, stderr %r (want %r)" % (" ".join(cmd[1:]), r.returncode, r.stderr.strip(), word))
r = run([turn, "--loa", "250", "--force", "--json"])
expect(r.returncode == 0, "--loa 250 --force must run: %s" % r.stderr)

# vessel-track on the analytic scenario
scen = "vessel-cli-scenario.h5"
r = run([writer, scen])
expect(r.returncode == 0, "write_scenario: %s" % r.stderr)
r = run([track, "--scenario", scen, "--delta-eta", "0.2", "--loa", "100"])
expect(r.returncode != 0 and "0.200" in r.stderr and "+0.350" in r.stderr, "missing delta-eta: exit %d, %r" % (r.returncode, r.stderr.strip()))
r = run([track, "--scenario", scen, "--delta-eta", "0.35", "--loa", "30"])
expect(r.returncode != 0 and "LOA 30" in r.stderr, "LOA 30: %r" % r.stderr.strip())
r = run([track, "--scenario", scen, "--delta-eta", "0.35", "--direction", "south", "--loa", "50", "--autopilot", "los-pid", "--csv", "cli-track.csv", "--geojson", "cli-track.geojson"])
expect(r.returncode == 0, "vessel-track: %s" % r.stderr)
if r.returncode == 0:
    j = json.loads(r.stdout)
    expect(j["completed"] and j["event"] is None and len(j["stations"]) == 11 and all(s["crossed"] for s in j["stations"]), "southbound 50 m los-pid transit: completed %s, event %s" % (j["completed"], j["event"]))
    g = json.load(open("cli-track.geojson"))
    lon, lat = g["geometry"]["coordinates"][0]
    expect(g["geometry"]["type"] == "LineString" and 28.9 < lon < 29.2 and 40.9 < lat < 41.3, "GeoJSON track not in lon/lat of the Bosphorus: %s %s" % (lon, lat))
    expect(sum(1 for _ in open("cli-track.csv")) > 100, "CSV track too short")
print("check_cli: %d failure(s)" % failures)
sys.exit(1 if failures else 0)
