; s3o bench generate: family tidy-both, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n08-o10-p2-c3-s20823  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 8  goal objects: 10
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=20823, speed=0.4
(define (problem s3o_tidy_both-k1)
  (:domain s3o_tidy_both)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_loc04 - location
    l_loc05 - location
    l_loc06 - location
    l_loc07 - location
    l_start - location
    o_obj01 - item
    o_obj02 - item
    o_obj03 - item
    o_obj04 - item
    o_obj05 - item
    o_obj06 - item
    o_obj07 - item
    o_obj08 - item
    o_obj09 - item
    o_obj10 - item
    lvl0 - level
    lvl1 - level
    lvl2 - level
    lvl3 - level
  )
  (:init
    (robot-at l_start)
    (hand-empty)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc05)
    (at o_obj06 l_loc06)
    (at o_obj07 l_loc07)
    (at o_obj08 l_loc03)
    (at o_obj09 l_loc07)
    (at o_obj10 l_loc06)
    (to-collect o_obj03)
    (to-collect o_obj04)
    (to-collect o_obj05)
    (to-collect o_obj06)
    (to-collect o_obj07)
    (to-collect o_obj08)
    (to-collect o_obj09)
    (to-collect o_obj10)
    (to-place o_obj01)
    (to-place o_obj02)
    (target o_obj01 l_loc01)
    (target o_obj02 l_loc06)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_loc03)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 334)
    (= (travel l_loc01 l_loc03) 292)
    (= (travel l_loc01 l_loc04) 368)
    (= (travel l_loc01 l_loc05) 275)
    (= (travel l_loc01 l_loc06) 383)
    (= (travel l_loc01 l_loc07) 252)
    (= (travel l_loc01 l_start) 310)
    (= (travel l_loc02 l_loc01) 334)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 373)
    (= (travel l_loc02 l_loc04) 245)
    (= (travel l_loc02 l_loc05) 397)
    (= (travel l_loc02 l_loc06) 249)
    (= (travel l_loc02 l_loc07) 339)
    (= (travel l_loc02 l_start) 443)
    (= (travel l_loc03 l_loc01) 292)
    (= (travel l_loc03 l_loc02) 373)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 388)
    (= (travel l_loc03 l_loc05) 260)
    (= (travel l_loc03 l_loc06) 415)
    (= (travel l_loc03 l_loc07) 344)
    (= (travel l_loc03 l_start) 321)
    (= (travel l_loc04 l_loc01) 368)
    (= (travel l_loc04 l_loc02) 245)
    (= (travel l_loc04 l_loc03) 388)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 422)
    (= (travel l_loc04 l_loc06) 234)
    (= (travel l_loc04 l_loc07) 381)
    (= (travel l_loc04 l_start) 474)
    (= (travel l_loc05 l_loc01) 275)
    (= (travel l_loc05 l_loc02) 397)
    (= (travel l_loc05 l_loc03) 260)
    (= (travel l_loc05 l_loc04) 422)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 444)
    (= (travel l_loc05 l_loc07) 318)
    (= (travel l_loc05 l_start) 262)
    (= (travel l_loc06 l_loc01) 383)
    (= (travel l_loc06 l_loc02) 249)
    (= (travel l_loc06 l_loc03) 415)
    (= (travel l_loc06 l_loc04) 234)
    (= (travel l_loc06 l_loc05) 444)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_loc07) 386)
    (= (travel l_loc06 l_start) 492)
    (= (travel l_loc07 l_loc01) 252)
    (= (travel l_loc07 l_loc02) 339)
    (= (travel l_loc07 l_loc03) 344)
    (= (travel l_loc07 l_loc04) 381)
    (= (travel l_loc07 l_loc05) 318)
    (= (travel l_loc07 l_loc06) 386)
    (= (travel l_loc07 l_loc07) 0)
    (= (travel l_loc07 l_start) 332)
    (= (travel l_start l_loc01) 310)
    (= (travel l_start l_loc02) 443)
    (= (travel l_start l_loc03) 321)
    (= (travel l_start l_loc04) 474)
    (= (travel l_start l_loc05) 262)
    (= (travel l_start l_loc06) 492)
    (= (travel l_start l_loc07) 332)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09) (inhand o_obj10) (placed o_obj01) (placed o_obj02)))
  (:metric minimize (total-cost)))
