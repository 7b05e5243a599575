"""What the detachment study's test scripts share: the study's folder on the
import path, and the failures that check collects and finish reports"""
import os
import sys

PROJECT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
STUDY = os.path.join(PROJECT, "tutorials", "detachment", "convergence")
sys.path.insert(0, STUDY)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def finish(passed):
    """Each failure, exit 1; else the line passed"""
    if failures:
        print("\n".join(failures))
        sys.exit(1)
    print(passed)
