"""The simulated world in engine-independent terms: the hand (xacro, tendons, springs), the water
(drag, suction on the object), geometry and analytic distances, the scene handed to an adapter.

May import `physics` and `paths`; never trials, runs, scoring, logs or an engine."""
