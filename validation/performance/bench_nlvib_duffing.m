% NLvib's Duffing FRF (EXAMPLES/01_Duffing/Duffing.m: its parameters, H = 7,
% N = 4 H + 1, Om 0.5 .. 1.6, ds = 0.01, no analytical Jacobian), timed, for
% bench_nlvib (validation/performance/bench_nlvib.cpp). NLvib is not part of rub
% (GPL; fetch it, never vendor it): its folder comes from the environment
% variable NLVIB_DIR. Under Octave 7 NLvib's SRC/solve_and_continue.m needs
% optimset("fsolve") in place of optimset(@fsolve).
% Prints, on lines bench_nlvib parses:
%   nlvib points <n> cpu_s <s> wall_s <s>
%   nlvib peak <a_max> at <Om> (parabola through the three largest points in arc length)
%   nlvib point <Om> <a>       (every point of the curve)
nlvib = getenv('NLVIB_DIR');
if isempty(nlvib)
  error('NLVIB_DIR is not set');
end
addpath(fullfile(nlvib, 'SRC'));
addpath(fullfile(nlvib, 'EXAMPLES', '01_Duffing'));
mu = 1; zeta = 0.05; kappa = 1; gamma = 0.1; P = 0.18;
H = 7; N = 4*H+1; Om_s = .5; Om_e = 1.6;
Q = (-Om_s^2*mu+1i*Om_s*zeta+kappa)\P;
x0 = [0;real(Q);-imag(Q);zeros(2*(H-1),1)];
ds = .01;
Sopt = struct('jac','none');
c0 = cputime; t0 = tic;
evalc('X = solve_and_continue(x0, @(X) HB_residual_Duffing(X,mu,zeta,kappa,gamma,P,H,N), Om_s, Om_e, ds, Sopt);');
cpu = cputime - c0; wall = toc(t0);
Om = X(end,:);
a = sqrt(X(2,:).^2 + X(3,:).^2);
printf('nlvib points %d cpu_s %.6f wall_s %.6f\n', numel(Om), cpu, wall);
% The peak: a parabola a(s) through the largest point and its neighbours, s the
% arc length in (Om, a).
[~, i] = max(a);
i = min(max(i, 2), numel(a) - 1);
s = [0, cumsum(sqrt(diff(Om).^2 + diff(a).^2))];
j = i-1:i+1;
pa = polyfit(s(j) - s(i), a(j), 2);
po = polyfit(s(j) - s(i), Om(j), 2);
sp = -pa(2) / (2 * pa(1));
printf('nlvib peak %.12g at %.12g\n', polyval(pa, sp), polyval(po, sp));
for k = 1:numel(Om)
  printf('nlvib point %.12g %.12g\n', Om(k), a(k));
end
