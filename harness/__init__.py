"""Engine-independent core of suctionbench: physics, hand, trials, experiments, scoring."""
