version: 1
description: >
  Sequences joined by "and": "pick up the teddy and put it next to the red mug" is two steps,
  "it" the teddy; "put the duck next to the blue mug and the ball next to the red mug" borrows
  the verb for the second place; "put it back" after a plan returns the last object moved.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: pick up the teddy and put it next to the red mug
    expect: {picks: 4, after: {next_to: [[4, 1]], held: null}}
  - user: put the duck next to the blue mug and the ball next to the red mug
    expect: {picks: [3, 7], after: {next_to: [[3, 2], [7, 1]], held: null}}
  - user: put the ball back where it was
    expect: {places: {object: 7, near: [0.66, 0.27]}, after: {unmoved: [7], held: null}}
