; s3o bench generate: family tidy-capacity, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n10-o14-p0-c3-s11018  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 10  goal objects: 14
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=11018, speed=0.4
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
    l_loc08 - location
    l_loc09 - location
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
    o_obj11 - item
    o_obj12 - item
    o_obj13 - item
    o_obj14 - item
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
    (at o_obj08 l_loc08)
    (at o_obj09 l_loc09)
    (at o_obj10 l_loc04)
    (at o_obj11 l_loc08)
    (at o_obj12 l_loc02)
    (at o_obj13 l_loc03)
    (at o_obj14 l_loc09)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_loc06)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 279)
    (= (travel l_loc01 l_loc03) 356)
    (= (travel l_loc01 l_loc04) 252)
    (= (travel l_loc01 l_loc05) 367)
    (= (travel l_loc01 l_loc06) 418)
    (= (travel l_loc01 l_loc07) 418)
    (= (travel l_loc01 l_loc08) 472)
    (= (travel l_loc01 l_loc09) 390)
    (= (travel l_loc01 l_start) 306)
    (= (travel l_loc02 l_loc01) 279)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 285)
    (= (travel l_loc02 l_loc04) 228)
    (= (travel l_loc02 l_loc05) 330)
    (= (travel l_loc02 l_loc06) 344)
    (= (travel l_loc02 l_loc07) 351)
    (= (travel l_loc02 l_loc08) 404)
    (= (travel l_loc02 l_loc09) 312)
    (= (travel l_loc02 l_start) 227)
    (= (travel l_loc03 l_loc01) 356)
    (= (travel l_loc03 l_loc02) 285)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 312)
    (= (travel l_loc03 l_loc05) 284)
    (= (travel l_loc03 l_loc06) 325)
    (= (travel l_loc03 l_loc07) 355)
    (= (travel l_loc03 l_loc08) 319)
    (= (travel l_loc03 l_loc09) 256)
    (= (travel l_loc03 l_start) 267)
    (= (travel l_loc04 l_loc01) 252)
    (= (travel l_loc04 l_loc02) 228)
    (= (travel l_loc04 l_loc03) 312)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 345)
    (= (travel l_loc04 l_loc06) 367)
    (= (travel l_loc04 l_loc07) 370)
    (= (travel l_loc04 l_loc08) 430)
    (= (travel l_loc04 l_loc09) 340)
    (= (travel l_loc04 l_start) 255)
    (= (travel l_loc05 l_loc01) 367)
    (= (travel l_loc05 l_loc02) 330)
    (= (travel l_loc05 l_loc03) 284)
    (= (travel l_loc05 l_loc04) 345)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 409)
    (= (travel l_loc05 l_loc07) 438)
    (= (travel l_loc05 l_loc08) 337)
    (= (travel l_loc05 l_loc09) 337)
    (= (travel l_loc05 l_start) 328)
    (= (travel l_loc06 l_loc01) 418)
    (= (travel l_loc06 l_loc02) 344)
    (= (travel l_loc06 l_loc03) 325)
    (= (travel l_loc06 l_loc04) 367)
    (= (travel l_loc06 l_loc05) 409)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_loc07) 241)
    (= (travel l_loc06 l_loc08) 376)
    (= (travel l_loc06 l_loc09) 274)
    (= (travel l_loc06 l_start) 318)
    (= (travel l_loc07 l_loc01) 418)
    (= (travel l_loc07 l_loc02) 351)
    (= (travel l_loc07 l_loc03) 355)
    (= (travel l_loc07 l_loc04) 370)
    (= (travel l_loc07 l_loc05) 438)
    (= (travel l_loc07 l_loc06) 241)
    (= (travel l_loc07 l_loc07) 0)
    (= (travel l_loc07 l_loc08) 417)
    (= (travel l_loc07 l_loc09) 310)
    (= (travel l_loc07 l_start) 330)
    (= (travel l_loc08 l_loc01) 472)
    (= (travel l_loc08 l_loc02) 404)
    (= (travel l_loc08 l_loc03) 319)
    (= (travel l_loc08 l_loc04) 430)
    (= (travel l_loc08 l_loc05) 337)
    (= (travel l_loc08 l_loc06) 376)
    (= (travel l_loc08 l_loc07) 417)
    (= (travel l_loc08 l_loc08) 0)
    (= (travel l_loc08 l_loc09) 316)
    (= (travel l_loc08 l_start) 383)
    (= (travel l_loc09 l_loc01) 390)
    (= (travel l_loc09 l_loc02) 312)
    (= (travel l_loc09 l_loc03) 256)
    (= (travel l_loc09 l_loc04) 340)
    (= (travel l_loc09 l_loc05) 337)
    (= (travel l_loc09 l_loc06) 274)
    (= (travel l_loc09 l_loc07) 310)
    (= (travel l_loc09 l_loc08) 316)
    (= (travel l_loc09 l_loc09) 0)
    (= (travel l_loc09 l_start) 285)
    (= (travel l_start l_loc01) 306)
    (= (travel l_start l_loc02) 227)
    (= (travel l_start l_loc03) 267)
    (= (travel l_start l_loc04) 255)
    (= (travel l_start l_loc05) 328)
    (= (travel l_start l_loc06) 318)
    (= (travel l_start l_loc07) 330)
    (= (travel l_start l_loc08) 383)
    (= (travel l_start l_loc09) 285)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09) (inhand o_obj10) (inhand o_obj11) (inhand o_obj12) (inhand o_obj13) (inhand o_obj14)))
  (:metric minimize (total-cost)))
