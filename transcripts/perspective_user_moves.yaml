version: 1
description: >
  "I'm standing behind you" mid-conversation: the same words, "the block on the left",
  now mean the robot's left; "from where I stand" keeps the user's frame.
scene: {file: scenes/blocks_left.json}
user_position: front
grounder: adcg
policy: pomdp
turns:
  - user: pick up the block on the left
    expect: {picks: 2}
  - user: put it back
  - user: I'm standing behind you
    expect: {says: "behind me"}
  - user: from where I stand, pick up the block on the left
    expect: {picks: 1}
  - user: put it back
  - set: {user: right}
  - user: pick up the block on my left
    expect: {picks: 4}
