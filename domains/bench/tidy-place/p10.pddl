; s3o bench generate: family tidy-place, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n08-o10-p3-c0-s809  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 8  goal objects: 10
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=809, speed=0.4
(define (problem s3o_tidy_place-k1)
  (:domain s3o_tidy_place)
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
    (at o_obj08 l_loc05)
    (at o_obj09 l_loc03)
    (at o_obj10 l_loc02)
    (to-collect o_obj04)
    (to-collect o_obj05)
    (to-collect o_obj06)
    (to-collect o_obj07)
    (to-collect o_obj08)
    (to-collect o_obj09)
    (to-collect o_obj10)
    (to-place o_obj01)
    (to-place o_obj02)
    (to-place o_obj03)
    (target o_obj01 l_loc05)
    (target o_obj02 l_loc02)
    (target o_obj03 l_loc01)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 351)
    (= (travel l_loc01 l_loc03) 328)
    (= (travel l_loc01 l_loc04) 364)
    (= (travel l_loc01 l_loc05) 258)
    (= (travel l_loc01 l_loc06) 334)
    (= (travel l_loc01 l_loc07) 303)
    (= (travel l_loc01 l_start) 391)
    (= (travel l_loc02 l_loc01) 351)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 332)
    (= (travel l_loc02 l_loc04) 337)
    (= (travel l_loc02 l_loc05) 371)
    (= (travel l_loc02 l_loc06) 299)
    (= (travel l_loc02 l_loc07) 330)
    (= (travel l_loc02 l_start) 366)
    (= (travel l_loc03 l_loc01) 328)
    (= (travel l_loc03 l_loc02) 332)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 237)
    (= (travel l_loc03 l_loc05) 296)
    (= (travel l_loc03 l_loc06) 236)
    (= (travel l_loc03 l_loc07) 225)
    (= (travel l_loc03 l_start) 263)
    (= (travel l_loc04 l_loc01) 364)
    (= (travel l_loc04 l_loc02) 337)
    (= (travel l_loc04 l_loc03) 237)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 333)
    (= (travel l_loc04 l_loc06) 242)
    (= (travel l_loc04 l_loc07) 262)
    (= (travel l_loc04 l_start) 231)
    (= (travel l_loc05 l_loc01) 258)
    (= (travel l_loc05 l_loc02) 371)
    (= (travel l_loc05 l_loc03) 296)
    (= (travel l_loc05 l_loc04) 333)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 317)
    (= (travel l_loc05 l_loc07) 272)
    (= (travel l_loc05 l_start) 354)
    (= (travel l_loc06 l_loc01) 334)
    (= (travel l_loc06 l_loc02) 299)
    (= (travel l_loc06 l_loc03) 236)
    (= (travel l_loc06 l_loc04) 242)
    (= (travel l_loc06 l_loc05) 317)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_loc07) 247)
    (= (travel l_loc06 l_start) 273)
    (= (travel l_loc07 l_loc01) 303)
    (= (travel l_loc07 l_loc02) 330)
    (= (travel l_loc07 l_loc03) 225)
    (= (travel l_loc07 l_loc04) 262)
    (= (travel l_loc07 l_loc05) 272)
    (= (travel l_loc07 l_loc06) 247)
    (= (travel l_loc07 l_loc07) 0)
    (= (travel l_loc07 l_start) 288)
    (= (travel l_start l_loc01) 391)
    (= (travel l_start l_loc02) 366)
    (= (travel l_start l_loc03) 263)
    (= (travel l_start l_loc04) 231)
    (= (travel l_start l_loc05) 354)
    (= (travel l_start l_loc06) 273)
    (= (travel l_start l_loc07) 288)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09) (inhand o_obj10) (placed o_obj01) (placed o_obj02) (placed o_obj03)))
  (:metric minimize (total-cost)))
