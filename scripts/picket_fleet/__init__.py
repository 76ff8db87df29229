"""picket_fleet: the fleet command line (scripts/picket) as a small package.

runs: run folders and process records; checks: limits checked before anything starts; health: waiting
until what was started runs; netns: one network namespace per process; faults: injecting and healing;
invariants: what must hold after each fault, checked on the truth record; nemesis: seeded random faults;
commands: the sub-commands.
"""
