version: 1
description: >
  Answers read among the candidates (chatbot/clarify/among.py), with the user at the robot's
  left: "the one closest to me", "the tallest one" (never "nothing that tall on the table"),
  "this one" / "that one" as a yes (to "the red ball?", two of them, it asks on), "either", and an answer
  with a command after it ("the small one, then put it in the bowl"), split and both done.
scene: {file: scenes/balls_left.json}
grounder: auto
policy: pomdp
turns:
  - user: pick up the ball
    expect: {asks: true}
  - user: the one closest to me, please
    expect: {picks: 1}
  - user: put it back
    expect: {says: "back where it was"}
  - user: pick up the ball
    expect: {asks: true}
  - user: the biggest one
    expect: {picks: 2}
  - user: put it back
    expect: {says: "back where it was"}
  - user: pick up the ball
    expect: {asks: true}
  - user: either
    expect: {asks: false}
  - user: put it back
    expect: {says: "back where it was"}
  - user: pick up the ball
    expect: {asks: true, says: "the red ball?"}
  - user: this one
    expect: {asks: true, says: "the small red ball?"}
  - user: that one
    expect: {picks: 1}
  - user: put it back
    expect: {says: "back where it was"}
  - user: pick up the ball
    expect: {asks: true}
  - user: the small one, then put it in the bowl
    expect: {places: {object: 1, onto: 5}}
