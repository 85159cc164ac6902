#!/usr/bin/env python3
"""Where a cloud's instructions per parcel-step go (bench/cloud, issue 26): callgrind on a
prepared case over a few flow steps in flight, per function.

Usage: profile.py CASE K1 K2 [kinematic]
    CASE  a cloud case of the scale stage (scale.py makes them: work/runs/scale_*), set up
          to run at least K2 + 1 flow steps
    K1    the first flow step profiled (the release transient before it runs natively:
          --instr-atstart=no, instrumentation switched on by callgrind_control when the
          log shows step K1 - 1)
    K2    the last one
    kinematic  the case is OpenFOAM's kinematicCloud (icoUncoupledKinematicParcelFoam)

Callgrind dumps before each time increment (--dump-before Foam::Time::operator++), so each
dump from the second after the switch is one whole flow step, exactly; the first, partial,
is left out. A case already profiled (its log ends, its dumps are there) is annotated again,
not rerun. Prints and writes CASE/profile.txt: instructions per parcel-step over steps
K1 .. K2 (the parcels in flight at each step's start, from the log), and the top functions
by exclusive and inclusive instructions (callgrind_annotate of each dump, summed).
"""
import glob
import os
import pwd
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench  # noqa: E402


def profile(case, k1, k2, kinematic):
    """(parcel-steps, instructions, {function: exclusive instructions}) of steps K1 .. K2."""
    cmd = bench.solver(kinematic)
    log = os.path.join(case, "log.profile")
    out = os.path.join(case, "callgrind.prof")
    if not (os.path.isfile(log) and "\nEnd" in open(log).read() and glob.glob(out + ".*")):
        run(case, cmd, k1, k2, log, out)
    return annotate(case, k1, k2, kinematic, log, out)


def run(case, cmd, k1, k2, log, out):
    """Callgrind of cmd in case, instrumented from step K1 - 1 on, a dump per flow step."""
    for f in glob.glob(out + "*"):
        os.remove(f)
    bench.clean_times(case)
    cd = os.path.join(case, "system", "controlDict")
    text = open(cd).read()
    dt = float(re.search(r"(?m)^deltaT\s+([^;]+);", text).group(1))
    text = re.sub(r"(?m)^(endTime\s+)[^;]+;", r"\g<1>%.12g;" % ((k2 + 1) * dt), text)
    text = re.sub(r"(?m)^(writeInterval\s+)[^;]+;", r"\g<1>%d;" % (k2 + 1000), text)
    open(cd, "w").write(text)
    with open(log, "w") as f:
        # a dump before each time increment: one whole flow step (the solver's own functions
        # may be inlined or, kinematicCloud's, stripped of their names: Time is in a library)
        p = subprocess.Popen(["valgrind", "--tool=callgrind", "--instr-atstart=no",
                              "--dump-before=Foam::Time::operator++()",
                              "--callgrind-out-file=" + out] + cmd,
                             cwd=case, stdout=f, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL)
    # step K1 - 1 starts (Time = K1 - 1 dt): switch on; its dump is partial
    on = "Time = %.8g" % ((k1 - 1) * dt)
    switched = False
    while p.poll() is None:
        if not switched and on in open(log).read():
            # vgdb finds the process by its user's name, which valgrind takes from the
            # password database and vgdb from USER
            env = dict(os.environ, USER=pwd.getpwuid(os.getuid()).pw_name)
            # (its vgdb may outlive it, holding its output open: a file, not a pipe)
            ctl = os.path.join(case, "log.callgrind_control")
            with open(ctl, "w") as f:
                rc = subprocess.call(["callgrind_control", "-i", "on", str(p.pid)], env=env,
                                     stdout=f, stderr=subprocess.STDOUT)
            if rc != 0 or "OK." not in open(ctl).read():
                p.kill()
                bench.fail("callgrind_control -i on failed (see %s)" % ctl)
            switched = True
        time.sleep(0.2)
    if p.returncode != 0 or not switched:
        bench.fail("callgrind of %s failed or never reached step %d (see %s)" % (case, k1, log))


def annotate(case, k1, k2, kinematic, log, out):
    dumps = sorted(glob.glob(out + ".*"), key=lambda f: int(f.rsplit(".", 1)[1]))
    # the last dump is the rest of the run (its end): the evolutions are the ones before
    dumps = [d for d in dumps if "Trigger: Program termination" not in open(d).read(4000)]
    steps, _ = bench.flow_steps(log, kinematic)
    # dump 0: the rest of step K1 - 1 after the switch; then steps K1 .. K2 (and K2 + 1
    # with --dump-after)
    whole = dumps[1:k2 - k1 + 2]
    if len(whole) != k2 - k1 + 1:
        bench.fail("%d whole flow steps dumped, %d expected" % (len(whole), k2 - k1 + 1))
    total = sum(int(re.search(r"(?m)^summary: (\d+)", open(d).read()).group(1)) for d in whole)
    # step k (1-based: Time = k dt) is steps[k - 1]; it moves the parcels in flight at its start
    parcel_steps = sum(steps[k - 2][1] for k in range(k1, k2 + 1))
    # callgrind_annotate reads one profile (further arguments are source files): each dump
    # on its own, the functions summed over them
    functions, inclusive = {}, {}
    for d in whole:
        for opt, into in (("no", functions), ("yes", inclusive)):
            ann = subprocess.run(["callgrind_annotate", "--inclusive=" + opt, "--threshold=99",
                                  "--auto=no", d], capture_output=True, text=True,
                                 check=True).stdout
            # "1,234 ( 5.67%)  file:function [object]"; the file has no colon, the function may
            for m in re.finditer(
                    r"(?m)^\s*([\d,]+) \(\s*[\d.]+%\)\s+[^:\s]+:(.+?)(?: \[[^]]*\])?$", ann):
                name = m.group(2).strip()
                into[name] = into.get(name, 0) + int(m.group(1).replace(",", ""))
    report = ("%s: steps %d-%d, %d parcel-steps, %d instructions, %.0f per parcel-step\n"
              % (os.path.basename(case), k1, k2, parcel_steps, total, total / parcel_steps))
    with open(os.path.join(case, "profile.txt"), "w") as f:
        f.write(report)
        for what, table in (("exclusive", functions), ("inclusive", inclusive)):
            f.write("\n== %s, per parcel-step ==\n" % what)
            for name, n in sorted(table.items(), key=lambda x: -x[1]):
                f.write("%10.1f  %5.2f%%  %s\n" % (n / parcel_steps, 100.0 * n / total, name))
    print(report, end="")
    return parcel_steps, total, functions


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    profile(os.path.abspath(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]),
            len(sys.argv) == 5 and sys.argv[4] == "kinematic")


if __name__ == "__main__":
    main()
