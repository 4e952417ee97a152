version: 1
description: "worker behind the robot using labels as names: can in bowl, hand-overs, do the same, put back"
scene: {file: scenes/labels.json}
grounder: auto
policy: pomdp
turns:
  - user: can 7 in the bowl, can 12 next to the bottle
    expect: {after: {rests_on: [[5, 7]], next_to: [[6, 8]], unmoved: [8]}}
  - user: hand me the dad mug
    expect: {after: {moved: [3], held: null, in_front_of: [[3, 4]]}}
  - user: same with mom
    expect: {after: {moved: [4], held: null}}
  - user: both mugs back
    expect: {after: {unmoved: [3, 4]}}
  - user: what's in the bowl
    expect: {says: "can"}
  - user: coke in front of sprite, 12 back where it was, and the dad mug next to the bottle
    expect: {after: {in_front_of: [[1, 2]], unmoved: [6, 2], moved: [1, 3], next_to: [[3, 8]], rests_on: [[5, 7]]}}
