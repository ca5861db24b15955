% ASP problem (events, clingo 5) written by s3o (s3o_compile.emit)
% scene: tidy-home  sha256: e3409352cfd19230c2a7425257a7b3d498d20d38fc499dd9c497480ef2e262d9
% partition rank: 1  locations: 3  goal objects: 4
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% 4 events, capacity None, drop-off None
event(c(o_can_green)).
pickup(c(o_can_green)).
entry(c(o_can_green),l_l1).
exit(c(o_can_green),l_l1).
manipulation_cost(c(o_can_green),50).
event(c(o_can_red)).
pickup(c(o_can_red)).
entry(c(o_can_red),l_l1).
exit(c(o_can_red),l_l1).
manipulation_cost(c(o_can_red),50).
event(c(o_can_blue)).
pickup(c(o_can_blue)).
entry(c(o_can_blue),l_l2).
exit(c(o_can_blue),l_l2).
manipulation_cost(c(o_can_blue),50).
event(d(o_apple)).
entry(d(o_apple),l_l1).
exit(d(o_apple),l_l1).
manipulation_cost(d(o_apple),100).
bound(325).
end_regret(c(o_can_blue),0).
end_regret(c(o_can_green),37).
end_regret(c(o_can_red),37).
end_regret(d(o_apple),37).
end_regret(s,0).
regret(c(o_can_blue),c(o_can_green),251).
regret(c(o_can_blue),c(o_can_red),251).
regret(c(o_can_blue),d(o_apple),251).
regret(c(o_can_green),c(o_can_blue),0).
regret(c(o_can_green),c(o_can_red),0).
regret(c(o_can_green),d(o_apple),0).
regret(c(o_can_red),c(o_can_blue),0).
regret(c(o_can_red),c(o_can_green),0).
regret(c(o_can_red),d(o_apple),0).
regret(d(o_apple),c(o_can_blue),0).
regret(d(o_apple),c(o_can_green),0).
regret(d(o_apple),c(o_can_red),0).
regret(s,c(o_can_blue),0).
regret(s,c(o_can_green),233).
regret(s,c(o_can_red),233).
regret(s,d(o_apple),233).
