% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: unreachable  sha256: a06c50951869c17f33e1498a054ced7a1170e7ac875420d24d0953363ee40eec
% partition rank: 1  locations: 4  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_cup_1,l_l1).
at(o_cup_2,l_l2).
at(o_glass,l_l3).
bound(816).
end_regret(l_l1,0).
end_regret(l_l2,0).
end_regret(l_l3,0).
end_regret(l_start,0).
leg(l_l1,l_l2,336).
leg(l_l1,l_l3,333).
leg(l_l2,l_l1,336).
leg(l_l2,l_l3,289).
leg(l_l3,l_l1,333).
leg(l_l3,l_l2,289).
leg(l_start,l_l1,238).
leg(l_start,l_l2,370).
leg(l_start,l_l3,352).
regret(l_l1,l_l2,47).
regret(l_l1,l_l3,44).
regret(l_l2,l_l1,98).
regret(l_l2,l_l3,0).
regret(l_l3,l_l1,95).
regret(l_l3,l_l2,0).
regret(l_start,l_l1,0).
regret(l_start,l_l2,81).
regret(l_start,l_l3,63).
