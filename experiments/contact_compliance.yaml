schema_version: 1
name: contact_compliance
description: >
  The contact probe: the fingertip pad pressed on a flat plate and on the 48 mm PVC
  tube with a set normal force in each engine; the resting gap at the orifice, the penetration,
  the contact stiffness and eq. 5's suction at that gap. A diagnostic of the engines' contact
  models (docs/contact_compliance.md), not a result of the paper: no claims.
paper: "Sec. III-B, Fig. 4 and eq. 5 (the gap); Sec. IV-A (the 48 mm tube)"
kind: contact_probe
engines: [mujoco, pybullet, dart, klampt]
sweep:
  normal_force_n: [0.1, 0.5, 1.0, 2.0, 5.0]
  surfaces: [plate, tube]
tags: [diagnostic, contact]
profiles:
  ci:
    sweep: {normal_force_n: [1.0]}
