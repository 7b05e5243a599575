"""Running a program with its output into a log file while its progress
lines show on the terminal: one place for the scripts that run the solvers
(compareMethods, tutorials/dislodgement/compareMethods.py).

    import loggedRun                           (bin/ is on sys.path, see below)
    rc = loggedRun.run(["lbmDem", "scene.json"], "log.lbmDem", "lbmDem")

The log gets every byte the program writes (stdout and stderr). A progress
line is the one src/dem/progress.h prints (lbmDem, demRun, resolvedDemFoam):
    t = 0.0001 s ( 50.0%), 2.0 s elapsed, 2.0 s left, 3.1e+06 MLUPS
On a terminal the latest one is shown in place (carriage return), ended by a
newline when the program ends; elsewhere (a pipe, a file) each is a line.

Scripts outside bin/ import it with
    sys.path.insert(0, os.path.join(PROJECT, "bin"))
(PROJECT the project folder, etc/bashrc's FINES_DIR).
"""
import re
import subprocess
import sys

PROGRESS = re.compile(rb"^t = \S+ s \(\s*[0-9.]+%\)")


class _Display:
    """The progress lines on stdout: in place on a terminal, else one a line."""

    def __init__(self, stream):
        self.stream = stream
        self.in_place = stream.isatty()
        self.shown = False

    def show(self, text):
        if self.in_place:
            # \033[K clears the rest of a longer line before it
            self.stream.write("\r" + text + "\033[K")
        else:
            self.stream.write(text + "\n")
        self.stream.flush()
        self.shown = True

    def end(self):
        if self.in_place and self.shown:
            self.stream.write("\n")
            self.stream.flush()


def run(command, log, label, **popen_args):
    """Run command (a list) with stdout and stderr into the file log, showing
    its progress lines as 'label: line'; popen_args go to subprocess.Popen
    (cwd, env). Returns the exit status."""
    display = _Display(sys.stdout)
    with open(log, "wb") as out:
        with subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              **popen_args) as child:
            for line in child.stdout:
                out.write(line)
                out.flush()  # the log stays current for tail -f
                if PROGRESS.match(line):
                    display.show(label + ": " + line.decode(errors="replace").rstrip())
            rc = child.wait()
    display.end()
    return rc
