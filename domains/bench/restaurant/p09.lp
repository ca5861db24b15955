% s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-o07-3  sha256: 9444c66b9e9c6bdf94d85a951c572aaf93c64473f581f2a095719ff05b79e970
% partition rank: 1  locations: 6  goal objects: 7
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_2,l_l2).
at(o_dish_3,l_l2).
at(o_dish_4,l_l3).
at(o_dish_5,l_l3).
at(o_dish_6,l_l4).
at(o_dish_7,l_l5).
bound(1408).
end_regret(l_l1,0).
end_regret(l_l2,0).
end_regret(l_l3,5).
end_regret(l_l4,40).
end_regret(l_l5,0).
end_regret(l_start,12).
leg(l_l1,l_l2,469).
leg(l_l1,l_l3,289).
leg(l_l1,l_l4,336).
leg(l_l1,l_l5,364).
leg(l_l2,l_l1,469).
leg(l_l2,l_l3,437).
leg(l_l2,l_l4,398).
leg(l_l2,l_l5,343).
leg(l_l3,l_l1,289).
leg(l_l3,l_l2,437).
leg(l_l3,l_l4,249).
leg(l_l3,l_l5,331).
leg(l_l4,l_l1,336).
leg(l_l4,l_l2,398).
leg(l_l4,l_l3,249).
leg(l_l4,l_l5,296).
leg(l_l5,l_l1,364).
leg(l_l5,l_l2,343).
leg(l_l5,l_l3,331).
leg(l_l5,l_l4,296).
leg(l_start,l_l1,231).
leg(l_start,l_l2,448).
leg(l_start,l_l3,277).
leg(l_start,l_l4,325).
leg(l_start,l_l5,343).
regret(l_l1,l_l2,126).
regret(l_l1,l_l3,0).
regret(l_l1,l_l4,82).
regret(l_l1,l_l5,28).
regret(l_l2,l_l1,226).
regret(l_l2,l_l3,148).
regret(l_l2,l_l4,144).
regret(l_l2,l_l5,7).
regret(l_l3,l_l1,51).
regret(l_l3,l_l2,99).
regret(l_l3,l_l4,0).
regret(l_l3,l_l5,0).
regret(l_l4,l_l1,133).
regret(l_l4,l_l2,95).
regret(l_l4,l_l3,0).
regret(l_l4,l_l5,0).
regret(l_l5,l_l1,121).
regret(l_l5,l_l2,0).
regret(l_l5,l_l3,42).
regret(l_l5,l_l4,42).
regret(l_start,l_l1,0).
regret(l_start,l_l2,117).
regret(l_start,l_l3,0).
regret(l_start,l_l4,83).
regret(l_start,l_l5,19).
