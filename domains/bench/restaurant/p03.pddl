; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o03-3  sha256: a315261206d889d1ca7f11885352d0f10a210e3a4c250ccb4c2fd17b71cd85ae
; partition rank: 1  locations: 4  goal objects: 3
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_restaurant-k1)
  (:domain s3o_restaurant)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_start - location
    o_dish_1 - item
    o_dish_2 - item
    o_dish_3 - item
  )
  (:init
    (robot-at l_start)
    (at o_dish_1 l_l1)
    (at o_dish_2 l_l2)
    (at o_dish_3 l_l3)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 328)
    (= (travel l_l1 l_l3) 319)
    (= (travel l_l1 l_start) 404)
    (= (travel l_l2 l_l1) 328)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 248)
    (= (travel l_l2 l_start) 276)
    (= (travel l_l3 l_l1) 319)
    (= (travel l_l3 l_l2) 248)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_start) 307)
    (= (travel l_start l_l1) 404)
    (= (travel l_start l_l2) 276)
    (= (travel l_start l_l3) 307)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3)))
  (:metric minimize (total-cost)))
