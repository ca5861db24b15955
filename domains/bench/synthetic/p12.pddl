; s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: synthetic-n09-3  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 9  goal objects: 12
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=911, speed=0.4
(define (problem s3o_synthetic-k1)
  (:domain s3o_synthetic)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_loc04 - location
    l_loc05 - location
    l_loc06 - location
    l_loc07 - location
    l_loc08 - location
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
    (at o_obj09 l_loc06)
    (at o_obj10 l_loc01)
    (at o_obj11 l_loc03)
    (at o_obj12 l_loc08)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 238)
    (= (travel l_loc01 l_loc03) 354)
    (= (travel l_loc01 l_loc04) 276)
    (= (travel l_loc01 l_loc05) 340)
    (= (travel l_loc01 l_loc06) 253)
    (= (travel l_loc01 l_loc07) 302)
    (= (travel l_loc01 l_loc08) 268)
    (= (travel l_loc01 l_start) 281)
    (= (travel l_loc02 l_loc01) 238)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 368)
    (= (travel l_loc02 l_loc04) 314)
    (= (travel l_loc02 l_loc05) 346)
    (= (travel l_loc02 l_loc06) 279)
    (= (travel l_loc02 l_loc07) 319)
    (= (travel l_loc02 l_loc08) 280)
    (= (travel l_loc02 l_start) 277)
    (= (travel l_loc03 l_loc01) 354)
    (= (travel l_loc03 l_loc02) 368)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 346)
    (= (travel l_loc03 l_loc05) 236)
    (= (travel l_loc03 l_loc06) 304)
    (= (travel l_loc03 l_loc07) 252)
    (= (travel l_loc03 l_loc08) 419)
    (= (travel l_loc03 l_start) 299)
    (= (travel l_loc04 l_loc01) 276)
    (= (travel l_loc04 l_loc02) 314)
    (= (travel l_loc04 l_loc03) 346)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_loc05) 351)
    (= (travel l_loc04 l_loc06) 263)
    (= (travel l_loc04 l_loc07) 303)
    (= (travel l_loc04 l_loc08) 303)
    (= (travel l_loc04 l_start) 324)
    (= (travel l_loc05 l_loc01) 340)
    (= (travel l_loc05 l_loc02) 346)
    (= (travel l_loc05 l_loc03) 236)
    (= (travel l_loc05 l_loc04) 351)
    (= (travel l_loc05 l_loc05) 0)
    (= (travel l_loc05 l_loc06) 296)
    (= (travel l_loc05 l_loc07) 248)
    (= (travel l_loc05 l_loc08) 407)
    (= (travel l_loc05 l_start) 271)
    (= (travel l_loc06 l_loc01) 253)
    (= (travel l_loc06 l_loc02) 279)
    (= (travel l_loc06 l_loc03) 304)
    (= (travel l_loc06 l_loc04) 263)
    (= (travel l_loc06 l_loc05) 296)
    (= (travel l_loc06 l_loc06) 0)
    (= (travel l_loc06 l_loc07) 252)
    (= (travel l_loc06 l_loc08) 315)
    (= (travel l_loc06 l_start) 261)
    (= (travel l_loc07 l_loc01) 302)
    (= (travel l_loc07 l_loc02) 319)
    (= (travel l_loc07 l_loc03) 252)
    (= (travel l_loc07 l_loc04) 303)
    (= (travel l_loc07 l_loc05) 248)
    (= (travel l_loc07 l_loc06) 252)
    (= (travel l_loc07 l_loc07) 0)
    (= (travel l_loc07 l_loc08) 367)
    (= (travel l_loc07 l_start) 260)
    (= (travel l_loc08 l_loc01) 268)
    (= (travel l_loc08 l_loc02) 280)
    (= (travel l_loc08 l_loc03) 419)
    (= (travel l_loc08 l_loc04) 303)
    (= (travel l_loc08 l_loc05) 407)
    (= (travel l_loc08 l_loc06) 315)
    (= (travel l_loc08 l_loc07) 367)
    (= (travel l_loc08 l_loc08) 0)
    (= (travel l_loc08 l_start) 347)
    (= (travel l_start l_loc01) 281)
    (= (travel l_start l_loc02) 277)
    (= (travel l_start l_loc03) 299)
    (= (travel l_start l_loc04) 324)
    (= (travel l_start l_loc05) 271)
    (= (travel l_start l_loc06) 261)
    (= (travel l_start l_loc07) 260)
    (= (travel l_start l_loc08) 347)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (inhand o_obj07) (inhand o_obj08) (inhand o_obj09) (inhand o_obj10) (inhand o_obj11) (inhand o_obj12)))
  (:metric minimize (total-cost)))
