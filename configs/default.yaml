# The default scenario: the CAT Vehicle tutorial's car-following experiment
# (configs/paper_velocity_control.yaml). It ends with the leader's profile and prints
# where its bag, CSVs and figure are.
doc: "the tutorial's car-following experiment (paper_velocity_control.yaml)"
args:
  r: {default: 2.5, doc: "the velocity controller's r, m/s"}
  out: {default: $(cwd)/runs/paper_velocity_control, doc: "where the bag, the CSVs and the figure go"}
  outputs: {default: all, choices: [all, bag, none], doc: "all: the bag, the CSVs and the figure; bag: the bag alone; none: nothing written"}
include:
  - file: paper_velocity_control.yaml
    args: {r: $(arg r), out: $(arg out), outputs: $(arg outputs)}
