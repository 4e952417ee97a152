version: 1
description: "cautious first-time user, polite multi-step block moves, undo and a swap"
scene: {file: scenes/towers.json}
grounder: auto
policy: pomdp
turns:
  - user: Hello. I would like you to take the white block off the right stack and place it on the orange block, please.
    expect: {places: {object: 5, onto: 6}, after: {rests_on: [[5, 6]], unmoved: [4]}}
  - user: Thank you. Could you now put the green block on top of the white one?
    expect: {places: {object: 3, onto: 5}, after: {rests_on: [[3, 5]]}}
  - user: Sorry, I think that was a mistake. Please undo that.
    expect: {after: {unmoved: [3], rests_on: [[3, 2]]}}
  - user: What is on top of the blue block right now?
    expect: {says: "green"}
  - user: Okay. Please swap the purple block and the brown block.
    expect: {after: {moved: [7, 9], right_of: [[7, 6]], left_of: [[9, 7]]}}
  - user: Lastly, please put everything back exactly where it was at the start.
    expect: {after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8, 9], held: null}}
