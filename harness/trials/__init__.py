"""One module per trial kind (acquisition, pinch, friction, suction curve): build a scene, step an
engine adapter under the harness's per-step hooks, classify the outcome; plus trial-record keys.
All share one stepping loop (`stepping`) and one rig set-up (`rig`: engine, suction law).

May import `model`, `physics`, `paths` and `suctionbench.adapters`; never runs, scoring or logs."""
