version: 1
description: >
  Questions about the table move nothing: how many, is there, what are you holding. Asked while
  the robot waits for an answer, they are answered and the question stays open.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: how many mugs are there?
    expect: {says: "Two: the medium red mug (1) and the medium blue mug (2)."}
  - user: is there a bottle?
    expect: {says: "No, I don't see any bottle on the table."}
  - user: what are you holding?
    expect: {says: "Nothing: my gripper is empty."}
  - user: pick up the mug
    expect: {asks: true}
  - user: how many blue things are there
    expect: {says: "Two: the medium blue mug (2) and the medium blue lego (9).", asks: false}
  - user: no, the blue one
    expect: {picks: 2}
  - user: what's in your hand
    expect: {says: "I'm holding the medium blue mug (2)."}
