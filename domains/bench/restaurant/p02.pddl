; s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: restaurant-o03-2  sha256: 92fc3aec2234044c1d9601514104c5d6f60ac061987a39c6f84d344ae066106a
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
    (= (travel l_l1 l_l2) 376)
    (= (travel l_l1 l_l3) 387)
    (= (travel l_l1 l_start) 454)
    (= (travel l_l2 l_l1) 376)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 290)
    (= (travel l_l2 l_start) 287)
    (= (travel l_l3 l_l1) 387)
    (= (travel l_l3 l_l2) 290)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_start) 268)
    (= (travel l_start l_l1) 454)
    (= (travel l_start l_l2) 287)
    (= (travel l_start l_l3) 268)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_dish_1) (inhand o_dish_2) (inhand o_dish_3)))
  (:metric minimize (total-cost)))
