; s3o bench generate: family tidy-capacity, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n08-o10-p0-c3-s10816  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 8  goal objects: 10
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=10816, speed=0.4
(define (problem s3o_tidy_capacity-k1)
  (:domain s3o_tidy_capacity)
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
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc05)
    (at o_obj06 l_loc06)
    (at o_obj07 l_loc07)
    (at o_obj08 l_loc07)
    (at o_obj09 l_loc06)
    (at o_obj10 l_loc02)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_loc05)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 318)
    (= (travel l_loc01 l_loc03) 389)
    (= (travel l_loc01 l_loc04) 265)
    (= (travel l_loc01 l_loc05) 321)
    (= (travel l_loc01 l_loc06) 293)
    (= (travel l_loc01 l_loc07) 265)
    (= (travel l_loc01 l_start) 298)
    (= (travel l_loc02 l_loc01) 318)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 465)
    (= (travel l_loc02 l_loc04) 310)
    (= (travel l_loc02 l_loc05) 311)
    (= (travel l_loc02 l_loc06) 318)
    (= (travel l_loc02 l_loc07) 368)
    (= (travel l_loc02 l_start) 261)
    (= (travel l_loc03 l_loc01) 389)
    (= (travel l_loc03 l_loc02) 465)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 356)
    (= (travel l_loc03 l_loc05) 370)
    (= (travel l_loc03 l_loc06) 348)
    (= (travel l_loc03 l_loc07) 422)
    (= (travel l_loc03 l_start) 477)
    (= (travel l_loc04 l_loc01) 265)
    (= (travel l_loc04 l_loc02) 310)
    (= (travel l_loc04 l_loc03) 356)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 259)
    (= (travel l_loc04 l_loc06) 228)
    (= (travel l_loc04 l_loc07) 329)
    (= (travel l_loc04 l_start) 324)
    (= (travel l_loc05 l_loc01) 321)
    (= (travel l_loc05 l_loc02) 311)
    (= (travel l_loc05 l_loc03) 370)
    (= (travel l_loc05 l_loc04) 259)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 236)
    (= (travel l_loc05 l_loc07) 386)
    (= (travel l_loc05 l_start) 350)
    (= (travel l_loc06 l_loc01) 293)
    (= (travel l_loc06 l_loc02) 318)
    (= (travel l_loc06 l_loc03) 348)
    (= (travel l_loc06 l_loc04) 228)
    (= (travel l_loc06 l_loc05) 236)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_loc07) 357)
    (= (travel l_loc06 l_start) 344)
    (= (travel l_loc07 l_loc01) 265)
    (= (travel l_loc07 l_loc02) 368)
    (= (travel l_loc07 l_loc03) 422)
    (= (travel l_loc07 l_loc04) 329)
    (= (travel l_loc07 l_loc05) 386)
    (= (travel l_loc07 l_loc06) 357)
    (= (travel l_loc07 l_loc07) 0)
    (= (travel l_loc07 l_start) 327)
    (= (travel l_start l_loc01) 298)
    (= (travel l_start l_loc02) 261)
    (= (travel l_start l_loc03) 477)
    (= (travel l_start l_loc04) 324)
    (= (travel l_start l_loc05) 350)
    (= (travel l_start l_loc06) 344)
    (= (travel l_start l_loc07) 327)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09) (inhand o_obj10)))
  (:metric minimize (total-cost)))
