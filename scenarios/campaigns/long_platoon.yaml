# String behaviour of a 100-vehicle platoon (scenarios/long_platoon.yaml):
# the paper's constant gap (time_headway_s 0) and the time-headway
# extension of docs/method.md 2.4a, under the paper's method and the
# baseline that uses the newest packet without prediction, and the
# zero-delay bound. One seed: a run with the network takes about a minute on
# one core (docs/results.md "Long platoons").
name: long_platoon
description: long_platoon.yaml, time headway {0, 0.5, 1} s x predecessor state {message, measured}, predicted, latest and the zero-delay bound.
scenario: ../long_platoon.yaml
methods: [predicted, latest, zero-delay]
seeds: [1]
grid:
  control.time_headway_s: [0, 0.5, 1]
  # The other candidate measured (docs/method.md 2.3a): the predecessor's
  # current state measured on board instead of estimated from the message.
  control.predecessor_state: [message, measured]
