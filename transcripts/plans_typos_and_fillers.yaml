version: 1
description: >
  A command is read after its command words' typos are corrected and hesitations dropped
  (chatbot/dialog/wording.py), keeping the commas the plan splits at: "thne" is "then" (not
  "the"), "pikc", "fornt", "nxet", "adn"; "um", "uh" and "like" before a verb go.
scene: {file: scenes/labels_names.json}
grounder: auto
policy: pomdp
turns:
  - user: pikc up the duck and thne put it in fornt of the tom mug
    expect: {picks: 9, after: {in_front_of: [[9, 2]], held: null}}
  - user: um, put the pepsi can nxet to the gran mug, and then, uh, put the 4 next to it
    expect: {picks: [3, 7], after: {next_to: [[3, 1], [7, 3]], held: null}}
  - user: could you like stakc block X on block Y adn then put the lipton behind the duck
    expect: {picks: [5, 4], after: {rests_on: [[5, 6]], behind: [[4, 9]], held: null}}
