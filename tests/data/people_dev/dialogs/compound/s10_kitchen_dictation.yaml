version: 1
description: voice dictation without punctuation, kitchen table (user behind the robot); then-chains, next to, undo, put back where it was, swap
scene: {file: scenes/s10_kitchen_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: pick up the blue ball then put it in the bowl then pick up the yellow ball and put that in the bowl too
    expect: {places: [{object: 3, onto: 1}, {object: 4, onto: 1}], after: {rests_on: [[3, 1], [4, 1]], unmoved: [1, 2, 5, 6, 7, 8, 9], held: null}}
  - user: now move the duck so its right next to the red ball
    expect: {after: {next_to: [[7, 2]], moved: [7], unmoved: [2], held: null}}
  - user: undo that
    expect: {after: {unmoved: [7], held: null}}
  - user: take the blue ball out of the bowl and put it back where it was
    expect: {after: {unmoved: [3], on_table: [3], rests_on: [[4, 1]], held: null}}
  - user: ok now swap the green mug and the green bottle
    expect: {after: {right_of: [[5, 9]], in_front_of: [[5, 9]], moved: [5, 9], held: null}}
