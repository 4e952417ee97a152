version: 1
description: teenager moves blocks between two towers and a row, gaming slang (user behind the robot)
scene: {file: scenes/s9_towers_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "yo take the yellow off the top of the left tower n drop it on the green stack"
    expect: {places: {object: 3, onto: 5}, after: {rests_on: [[3, 5], [2, 1]]}}
  - user: "how many blocks in the left tower now"
    expect: {says: "2"}
  - user: "ok now swap the orange and the pink ones"
    expect: {after: {left_of: [[8, 6]], moved: [6, 8], unmoved: [7]}}
  - user: "put the purple one on the big white block and then the orange one on top of the purple"
    expect: {after: {rests_on: [[7, 9], [6, 7]]}}
  - user: "gimme the blue block from the left tower"
    expect: {after: {moved: [2], unmoved: [1], rests_on: [[3, 5]]}}
