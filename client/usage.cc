#include "client/usage.h"

namespace seaway::client {

std::string MainUsage() {
  return R"(usage: seaway [--server HOST:PORT] [--json] [--timeout SECONDS]
              [--tls-ca FILE [--tls-cert FILE --tls-key FILE]] [--token-file FILE] COMMAND ...

Client of seaway-server. The server address comes from --server, else $SEAWAY_SERVER,
else 127.0.0.1:50051. --json prints machine-readable JSON instead of tables.
Security (else $SEAWAY_TLS_CA, $SEAWAY_TLS_CERT, $SEAWAY_TLS_KEY, $SEAWAY_TOKEN_FILE):
  --tls-ca FILE       connect with TLS, verifying the server against these PEM CAs
  --tls-cert FILE, --tls-key FILE  present this client certificate (mutual TLS)
  --token-file FILE   send the bearer token in FILE with every call
  --routing-key KEY   send "seaway-route: KEY" with every call ($SEAWAY_ROUTE), for a proxy
                      that routes on it (deploy/nginx: HULL_ID@SPEEDkn, as `sweep` sends)

Commands:
  hull add NAME (--mesh FILE [--format gdf|nemoh|stl] [--scale S] | --builtin SPEC)
           [--mass KG] [--lcg X] [--tcg Y] [--vcg Z | --kg KG] [--gyradius KXX,KYY,KZZ]
           [--rho KG_M3] [--gravity M_S2] [--transom auto|none|PANELS] [--transom-model on|off]
           [--appendage FILE]
      Registers a hull and prints its hydrostatics. The same mesh with the same settings
      gives the same id (registering again changes nothing).
      --mesh FILE     the mean wetted hull (z <= 0, normals into the fluid); the format is
                      guessed from the extension (.gdf, .dat = nemoh, .stl) unless --format
      --scale S       multiply the mesh coordinates by S (e.g. 0.001 for millimetres)
      --mass KG       mass in kg (default: rho x displaced volume, free floating)
      --lcg/--tcg X   centre of gravity x, y in the mesh frame, m (default: LCB, TCB)
      --vcg Z         centre of gravity z in the mesh frame, m (negative below the waterline)
      --kg KG         centre of gravity height above the keel, m (instead of --vcg)
      --gyradius K    radii of gyration about G, m, as kxx,kyy,kzz
      --rho, --gravity  water density (default 1025) and gravity (default 9.81)
      --transom T     the transom (the flat aft face whose edge the flow leaves from):
                      auto (default): a built-in hull's own (phf, axe); for --mesh the
                      file's tag (ASCII STL solid named "transom"), else detected from the
                      geometry (refused, with the reason, when ambiguous); none; or PANELS,
                      1-based panel numbers of the file and ranges, e.g. 1-8,12 (--mesh only)
      --transom-model on|off  the transom flow model for this hull (default on); off on a
                      hull with a transom is another hull (another id)
      --appendage FILE  trim flaps and interceptors at the transom, and hydrofoils, one
                      per line:
                      NAME trim_flap chord_m=C span_m=S deflection_deg=D
                      NAME interceptor height_m=H span_m=S equivalent_chord_m=L
                        [fit=dawson-blount|villa-brizzolara]
                      NAME hydrofoil span_m=S chord_m=C x_m=X z_m=Z [y_m=Y]
                        [setting_deg=A] [thickness_ratio=T] [chordwise_panels=N]
                        [spanwise_panels=M]
                      (Savitsky-Brown flap model; interceptors as their equivalent flap;
                      hydrofoils panelled and solved with the hull, y_m > 0 a fin pair);
                      part of the hull's id; in calm water, coefficients and runs
  hull list                      one line per stored hull
  hull show ID                   the hull's dimensions, hydrostatics and restoring matrix
  hull export ID --format gdf|nemoh|vtk|vtp --out FILE
                                 the wetted mesh, for other codes (GDF, Nemoh) or ParaView
  hull delete ID                 removes the hull
  health                         asks the server whether it is serving
  prepare HULL --speed-kn V [--dt 0.05] [--memory-steps 100]
      Builds (once) the influence tables of the hull at forward speed V knots, time step dt
      seconds and K memory steps, with a progress bar, and prints their size and how they
      were obtained: "newly built", "already built" (held by the server) or "loaded from
      file" (built before a restart). The server keeps them under its data directory.
      Limits: speed 0..100 m/s (194 kn), dt in (0, 100] s, K 1..100000.
  coefficients HULL --speed-kn V --omega MIN:MAX:N [--heading DEG ...] [--dt S]
               [--memory-steps K] --out PREFIX
      Prepares the tables if needed, then writes the frequency-domain coefficients:
        PREFIX_radiation.csv   omega_e_rad_s,i,j,A,B  (A, B at encounter frequency; SI)
        PREFIX_excitation.csv  omega_rad_s,omega_e_rad_s,heading_deg,i,X_re,X_im
                               (per metre of wave amplitude)
        PREFIX_rao.csv         omega_rad_s,omega_e_rad_s,heading_deg,i,rao_abs,rao_phase_deg
                               (m/m, rad/m; only for hulls registered with --gyradius)
        PREFIX_deflection.csv  omega_e_rad_s,foil,i,X_re,X_im
                               (hulls with hydrofoils: the force per radian of harmonic
                               deflection, nose up about the quarter chord; modes 1, 3, 5)
      --omega  MIN:MAX:N (N values, rad/s, ends included) or a list W1,W2,...
      --heading  degrees, 180 = head seas; repeat the flag or give a comma list
      Each file starts with '#' lines: hull, speed, dt, K, frame, units, phase convention.
      Modes 1-6 about the mesh origin. Phases: exp(+i omega_e t), relative to the wave crest
      at the ship-frame origin.
  run HULL --speed-kn V --heading DEG (--regular a=A,T=T | --jonswap hs=HS,tp=TP[,gamma=G] |
      --spectrum FILE) --duration S [--dt S] [--memory-steps K] [--seed N] [--components N]
      [--point NAME=X,Y,Z ...] [--modes heave,pitch] [--route response|direct] [--linear-fk]
      [--ramp S] [--transient S] [--cross-flow-cd CD|shape] [--out FILE.csv]
      [--attitude level|calm-water|heave=H,trim=DEG] [--calm-water-max-iterations N]
      [--damping MODE=LIN[:QUAD] ...] [--thrust t=T0[,period=S,x=X,z=Z,angle=DEG]]
      [--thrust-model controller|constant]
      Runs the ship at V knots in the sea state (prepares the tables if needed), with a
      progress bar, and prints the statistics table: mean, standard deviation, significant
      amplitude (2 std), min, max, crests, troughs and std / std of the wave per channel.
      An identical request is answered from the stored run ("cached"; nothing recomputed).
      --regular a=,T=     amplitude m, period s
      --jonswap           Hs m, Tp s, gamma (default 3.3); --components N (default 200) and
                          --seed N (default 1) give the random components of a spectrum
      --spectrum FILE     rows "omega,S" (rad/s, m^2 s/rad); '#' comments, optional header
      --modes             free modes among surge,sway,heave,roll,pitch,yaw (default heave,pitch)
      --point NAME=X,Y,Z  outputs z_NAME, accel_z_NAME, rel_wave_NAME at a hull point (mesh
                          frame, m); repeat for more points
      --linear-fk         Froude-Krylov and hydrostatics on the mean hull (default: nonlinear,
                          on the actual wetted hull)
      --ramp S            the wave is raised over S seconds (default min(10, duration))
      --transient S       statistics skip t < S (default 0)
      --cross-flow-cd CD|shape
                          viscous cross-flow drag coefficient of every strip, 0..2 (0: none),
                          or 'shape' (the default): each strip's from its section shape,
                          4/3 cos(deadrise) in 0.25..1.33 (Shuford 1958)
      --damping MODE=LIN[:QUAD]
                          user damping of a free mode, F -= LIN x' + QUAD |x'| x' (N s/m and
                          N s^2/m^2, or N m s/rad and N m s^2/rad^2); repeat for more modes
      --thrust t=T0,...   propulsion with surge free (add surge to --modes): T0 the calm-water
                          thrust (= resistance, N) at this speed, the thrust line through
                          (x, 0, z) m at angle deg; --thrust-model controller (default: holds
                          the mean speed, period S, default 120 s) or constant (the ship loses
                          speed); prints the mean thrust, speed change and added resistance
      --out FILE.csv      time_s and one column per channel, '#' lines giving the run
      --attitude A        the hull's running attitude: level (default: the mesh as
                          registered), calm-water (the calm-water trim and rise at this
                          speed, dt and K: stored, or computed now as `seaway calm-water` and
                          stored; not converged: FAILED_PRECONDITION) or heave=H,trim=DEG
                          (m up, deg bow down, absolute; |trim| <= 10, |heave| <= 0.1 L_wl).
                          Tables, hydrostatics and mass are those of the hull placed there;
                          motions are relative to it; --point coordinates are on the hull
                          and move with it
      --calm-water-max-iterations N  with --attitude calm-water, 1..100 (default 20)
      Limits: duration (0, 86400] s, 2..1000000 steps, at most 32 points, N 1..10000.
  runs list [--hull ID] [--speed-kn V|MIN:MAX] [--heading DEG|MIN:MAX] [--hs M|MIN:MAX]
            [--tp S|MIN:MAX] [--since DATE] [--until DATE] [--limit N]
      Stored runs, newest first. Ranges are inclusive, either end may be empty ("3:");
      Hs/Tp are H = 2a and T for regular waves. DATE is UTC, YYYY-MM-DD[THH:MM:SS].
  runs show ID                   the stored run's request and statistics table
  runs export ID --out FILE.csv  the stored run's time series (as run --out)
  runs peaks ID [--channel NAME ...] [--transient S] [--out FILE.csv]
      Crests and troughs of each channel over t >= S (default: the run's --transient), from
      the window's mean (troughs as positive depths), with their exceedance distribution
      against the Rayleigh law of the channel's sigma (the paper's Fig. 7-9). Prints per
      channel the counts, the largest, and the mean of the highest 1/3 and 1/10 over sigma
      (Rayleigh: 2.00 and 2.55). --out writes every peak: '#' lines (run, window, units,
      sigma), then channel,kind,rank,time_s,amplitude,p_empirical,p_rayleigh,
      rayleigh_amplitude (rank 1 = largest, p_empirical = rank / (n + 1)).
      --channel NAME (repeatable, or NAME,NAME): only these channels (default all; "wave"
      is the wave elevation at the origin)
  runs spectrum ID [--channel NAME ...] [--segment N] [--transient S] [--out FILE.csv]
      One-sided response spectra S(omega) by Welch's method (Hann, 50% overlap), in
      unit^2 s/rad. Prints per channel the peak frequency and the spectral variance against
      the variance. --segment N samples per segment, 8..samples in the window; default the
      largest power of two <= min(samples / 8, 1024) (at least 15 segments).
      --out writes omega_rad_s,S_<channel>_<unit>,... (e.g. S_heave_m2_s_rad).
      Both compute on the server from the stored values on every call (not stored).
  calm-water HULL --speed-kn V[,V...] [--dt S] [--memory-steps K] [--max-iterations N]
      Calm-water running attitude per speed by the paper's iteration (free to heave and
      pitch, the hull re-clipped and its tables rebuilt at each new attitude): a table of
      speed (kn), Froude number U / sqrt(g L_wl), trim (deg, positive bow down) and rise of
      the centre of gravity (m, positive up), both relative to the hull at rest. Mass
      properties as registered (without --mass: the displacement at rest, G above B).
      Results are stored; an identical request is answered from the store ("cached").
      --max-iterations N  per speed, 1..100 (default 20); not converged: FAILED_PRECONDITION
  sweep (HULL | NAME --builtin SPEC | NAME --mesh FILE [hull add flags]) --speed-kn LIST
        --heading LIST --jonswap-grid hs=LIST,tp=LIST[,gamma=G] --duration S --out FILE.csv
        [--concurrency N] [run flags: --dt, --memory-steps, --seed, --components, --modes, ...]
      Every (speed, heading, hs, tp) of the grid as a run, N at a time (default 2, 1..64),
      over one server or a proxy: each call carries the metadata seaway-route = HULL_ID@SPEEDkn
      (deploy/nginx hashes on it). With a hull definition the hull is registered on every
      route first. Each finished case is appended to FILE at once; a sweep with the same FILE
      skips the cases already in it (stored runs come back from the server's store), and
      the file is rewritten in grid order at the end: speed_kn,heading_deg,hs_m,tp_s,run_id,
      cached,stored,run_seconds, then per channel _std, _significant_amplitude,
      _std_ratio_to_wave. RESOURCE_EXHAUSTED / UNAVAILABLE are retried (the server's hint,
      at most 30 attempts); failed cases are listed at the end (exit status 1).
  Streaming commands (prepare, coefficients, run, calm-water, sweep) wait for the server without a deadline
  unless --timeout is given; interrupting `run` cancels it (nothing is stored).
IDs and HULL: the full id (hull or run) or a unique prefix of at least 8 characters.

Built-in hulls (--builtin SPEC), SPEC = NAME[:KEY=VALUE[,KEY=VALUE]...]:
  hemisphere:radius=R,panels=N                floating hemisphere (defaults R 1 m, N 600)
  cylinder:radius=R,draft=T,panels=N          vertical circular cylinder
  box:length=L,beam=B,draft=T,panels=N        rectangular box barge
  wigley:model=I|II|III|IV|classic,length=L,panels=N,freeboard=F
                                              Wigley hulls of Journee (1992), and the
                                              classic parabolic Wigley
  phf:panels=N,freeboard=F                    fast transom monohull "PHF" (Enlarged Ship
                                              Concept), de Jong & van Walree (2009), Table 1
  axe:panels=N,freeboard=F                    the same with the Axe Bow
  Lengths in metres; N is the target panel count on the full wetted hull. Names and keys are
  case-insensitive; omitted keys take their defaults, e.g. "wigley:model=III,panels=800",
  "hemisphere:radius=1,panels=600", "phf", "axe".

Conventions: SI units; x forward, y to port, z up, z = 0 the calm waterline; rotations
right-handed (positive pitch = bow down).
Errors print one line "seaway: error: CODE: message" and exit with status 1 (2 for usage).
)";
}

}  // namespace seaway::client
