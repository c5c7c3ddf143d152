# Deterministic MADER trefoil trajectories (REFERENCE.md §2, supplementary
# material). The trefoil step displacement reaches ~0.41 m per 1 s step, so the
# obstacles declare max_speed 0.42 (what VO inflates by); the world warns when
# a behaviour moves faster than its declared max_speed.
name: trefoil
description: 12 obstacles on trefoil trajectories
map: {width: 10, height: 10}
robot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9]}
obstacles:
  - {id: 0, position: [2.0, 3.0], max_speed: 0.42, behaviour: {type: trefoil, direction: 1, phase: 0}}
  - {id: 1, position: [2.0, 5.0], max_speed: 0.42, behaviour: {type: trefoil, direction: -1, phase: 5}}
  - {id: 2, position: [2.0, 7.0], max_speed: 0.42, behaviour: {type: trefoil, direction: 1, phase: 10}}
  - {id: 3, position: [4.0, 3.0], max_speed: 0.42, behaviour: {type: trefoil, direction: -1, phase: 15}}
  - {id: 4, position: [4.0, 5.0], max_speed: 0.42, behaviour: {type: trefoil, direction: 1, phase: 20}}
  - {id: 5, position: [4.0, 7.0], max_speed: 0.42, behaviour: {type: trefoil, direction: -1, phase: 25}}
  - {id: 6, position: [6.0, 3.0], max_speed: 0.42, behaviour: {type: trefoil, direction: 1, phase: 30}}
  - {id: 7, position: [6.0, 5.0], max_speed: 0.42, behaviour: {type: trefoil, direction: -1, phase: 35}}
  - {id: 8, position: [6.0, 7.0], max_speed: 0.42, behaviour: {type: trefoil, direction: 1, phase: 40}}
  - {id: 9, position: [8.0, 3.0], max_speed: 0.42, behaviour: {type: trefoil, direction: -1, phase: 45}}
  - {id: 10, position: [8.0, 5.0], max_speed: 0.42, behaviour: {type: trefoil, direction: 1, phase: 50}}
  - {id: 11, position: [8.0, 7.0], max_speed: 0.42, behaviour: {type: trefoil, direction: -1, phase: 55}}
episode: {dt: 1.0, substeps: 20, max_steps: 400, collision: contact, seed: 1}
