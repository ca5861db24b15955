; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o09-3  sha256: bc5101b3805b6898f6916b5584b55b35c5f41c3207341ce4156532227a0bca87
; partition rank: 1  locations: 9  goal objects: 9
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_restaurant-k1)
  (:domain s3o_restaurant)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_l5 - location
    l_l6 - location
    l_l7 - location
    l_l8 - location
    l_start - location
    o_dish_1 - item
    o_dish_2 - item
    o_dish_3 - item
    o_dish_4 - item
    o_dish_5 - item
    o_dish_6 - item
    o_dish_7 - item
    o_dish_8 - item
    o_dish_9 - item
  )
  (:init
    (robot-at l_start)
    (at o_dish_1 l_l1)
    (at o_dish_2 l_l2)
    (at o_dish_3 l_l3)
    (at o_dish_4 l_l4)
    (at o_dish_5 l_l5)
    (at o_dish_6 l_l6)
    (at o_dish_7 l_l7)
    (at o_dish_8 l_l3)
    (at o_dish_9 l_l8)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 425)
    (= (travel l_l1 l_l3) 357)
    (= (travel l_l1 l_l4) 382)
    (= (travel l_l1 l_l5) 373)
    (= (travel l_l1 l_l6) 297)
    (= (travel l_l1 l_l7) 286)
    (= (travel l_l1 l_l8) 421)
    (= (travel l_l1 l_start) 390)
    (= (travel l_l2 l_l1) 425)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 285)
    (= (travel l_l2 l_l4) 341)
    (= (travel l_l2 l_l5) 260)
    (= (travel l_l2 l_l6) 366)
    (= (travel l_l2 l_l7) 349)
    (= (travel l_l2 l_l8) 302)
    (= (travel l_l2 l_start) 286)
    (= (travel l_l3 l_l1) 357)
    (= (travel l_l3 l_l2) 285)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 331)
    (= (travel l_l3 l_l5) 242)
    (= (travel l_l3 l_l6) 295)
    (= (travel l_l3 l_l7) 273)
    (= (travel l_l3 l_l8) 293)
    (= (travel l_l3 l_start) 273)
    (= (travel l_l4 l_l1) 382)
    (= (travel l_l4 l_l2) 341)
    (= (travel l_l4 l_l3) 331)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 289)
    (= (travel l_l4 l_l6) 414)
    (= (travel l_l4 l_l7) 387)
    (= (travel l_l4 l_l8) 239)
    (= (travel l_l4 l_start) 405)
    (= (travel l_l5 l_l1) 373)
    (= (travel l_l5 l_l2) 260)
    (= (travel l_l5 l_l3) 242)
    (= (travel l_l5 l_l4) 289)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_l6) 326)
    (= (travel l_l5 l_l7) 298)
    (= (travel l_l5 l_l8) 251)
    (= (travel l_l5 l_start) 315)
    (= (travel l_l6 l_l1) 297)
    (= (travel l_l6 l_l2) 366)
    (= (travel l_l6 l_l3) 295)
    (= (travel l_l6 l_l4) 414)
    (= (travel l_l6 l_l5) 326)
    (= (travel l_l6 l_l6) 200)
    (= (travel l_l6 l_l7) 236)
    (= (travel l_l6 l_l8) 375)
    (= (travel l_l6 l_start) 309)
    (= (travel l_l7 l_l1) 286)
    (= (travel l_l7 l_l2) 349)
    (= (travel l_l7 l_l3) 273)
    (= (travel l_l7 l_l4) 387)
    (= (travel l_l7 l_l5) 298)
    (= (travel l_l7 l_l6) 236)
    (= (travel l_l7 l_l7) 200)
    (= (travel l_l7 l_l8) 348)
    (= (travel l_l7 l_start) 304)
    (= (travel l_l8 l_l1) 421)
    (= (travel l_l8 l_l2) 302)
    (= (travel l_l8 l_l3) 293)
    (= (travel l_l8 l_l4) 239)
    (= (travel l_l8 l_l5) 251)
    (= (travel l_l8 l_l6) 375)
    (= (travel l_l8 l_l7) 348)
    (= (travel l_l8 l_l8) 200)
    (= (travel l_l8 l_start) 366)
    (= (travel l_start l_l1) 390)
    (= (travel l_start l_l2) 286)
    (= (travel l_start l_l3) 273)
    (= (travel l_start l_l4) 405)
    (= (travel l_start l_l5) 315)
    (= (travel l_start l_l6) 309)
    (= (travel l_start l_l7) 304)
    (= (travel l_start l_l8) 366)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3) (inhand o_dish_4) (inhand o_dish_5) (inhand o_dish_6) (inhand o_dish_7) (inhand o_dish_8) (inhand o_dish_9)))
  (:metric minimize (total-cost)))
