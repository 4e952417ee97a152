version: 1
description: >
  How people really type: a bare description is an instruction to pick it up; a kind
  that is not on the table is named, never swapped for another kind; a colour no object
  of that kind has is said, and the robot asks among those it has; a request for another
  kind during a question replaces the question; a verb alone asks which object.
scene: {file: scenes/kitchen.json}
grounder: adcg
policy: pomdp
turns:
  - user: blue mug
    expect: {picks: 2}
  - user: put it back
    expect: {places: {object: 2, near: [0.45, -0.2]}}
  - user: the bottle next to the teddy bear
    expect: {refuses: true, says: "I don't see a bottle on the table"}
  - user: pick up the yellow mug
    expect: {asks: true, says: "I don't see a yellow mug on the table."}
  - user: no, the duck
    expect: {picks: 3, says: "OK, leaving that question."}
  - user: put it down
    expect: {places: {object: 3, near: [0.62, 0.1]}}
  - user: grab
    expect: {refuses: true, says: "Which object?"}
