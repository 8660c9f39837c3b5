-- A lineage store of schema version 13 (engine version 5), the last before short checkpoints,
-- as sqlite3's .dump gives it: forage evolve --seed 4 --generations 3 --population 10. Every row
-- of it keeps its 8-byte checkpoints once migrated, and it must verify and replay as identical
-- (tests/cli/replay_cli_test.sh). Load it with: sqlite3 NEW.db < schema13-store.sql
PRAGMA application_id = 1179797317;
PRAGMA user_version = 13;
PRAGMA foreign_keys=OFF;
BEGIN TRANSACTION;
CREATE TABLE experiments (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  config_text TEXT NOT NULL,
  config_hash TEXT NOT NULL,
  description_text TEXT NOT NULL,
  description_hash TEXT NOT NULL,
  engine_version INTEGER NOT NULL,
  build TEXT NOT NULL
);
INSERT INTO experiments VALUES(1,'built-in demo',replace('[experiment]\nname = "built-in demo"\nseed = 4\nrepeats = 1\ngenerations = 3\ndescription = "built-in"\n\n[population]\nsize = 10\nseed_organism = 0\n\n[selection]\norder = ["elite", "roulette", "tournament"]\nelite = 0.05\nroulette = 0.15\ntournament = 0.0\ntournament_size = 5\n\n[reproduction]\nclone_probability = 0.3\ngraft_probability = 0.5\n\n[evaluation]\nfitness = "a"\ndirections = 2\nfoods = 3\nplacement = "directional"\nnoise = 0.05\nfood_distance = 4.0\nabsorption_radius = 2.0\ntimer = 10.0\nsettle_time = 2.0\n\n[physics]\ndt = 0.02\ngravity = -9.81\nsolver_iterations = 20\nerp = 0.2\ncfm = 1e-05\nfriction = 1.0\ncontact_erp = 0.2\ncontact_cfm = 1e-04\nmax_contacts = 4\ndensity = 500.0\nmotor_strength = 4000.0\nmax_joint_speed = 4.0\nspawn_gap = 0.05\npenetration_tolerance = 0.001\nbrain_updates_per_step = 2\ncontact_max_correcting_vel = 1.0\nmax_motor_acceleration = 5000.0\nmax_root_speed = 20.0\nmax_ground_penetration = 0.25\nmax_settle_energy_gain = 2.0\n','\n',char(10)),'4673988be4d989b4ae65b323fbdae74e',replace('# The genome of a Sims (1994) walker: a graph of boxes and a neural brain, co-evolved.\n# Grammar and meaning of every line: docs/genome-language.md. Lengths in metres, angles in\n# radians. Every rate is a probability per site (or per element/container for add/remove)\n# and per mutation pass; forage applies one pass to every offspring.\ndescription "sims-walker" version 1\n\nrate 0.01               # per-site mutation rate unless a part or a field overrides it\nlimit blocks 24         # most blocks a grown creature may have\n\npart node {\n  count 2..4            # nodes of a random genome\n  limit 8\n  add 0.02              # per genome: append a random node, connected from a random node\n  remove 0.01           # per non-root node\n  real size_x 0.1..1.0 init uniform mutate gauss 0.1\n  real size_y 0.1..1.0 init uniform mutate gauss 0.1\n  real size_z 0.1..1.0 init uniform mutate gauss 0.1\n  choice joint hinge:1 universal:1 mutate resample\n  real dof0_min -1.5..-0.1 init uniform mutate gauss 0.15\n  real dof0_max 0.1..1.5 init uniform mutate gauss 0.15\n  real dof1_min -1.5..-0.1 init uniform mutate gauss 0.15\n  real dof1_max 0.1..1.5 init uniform mutate gauss 0.15\n  int recursion 1..3 init uniform mutate step 1\n}\n\npart connection {\n  count 1..2            # outgoing connections of each node\n  limit 4\n  add 0.02              # per node\n  remove 0.01           # per connection\n  choice face px:1 nx:1 py:1 ny:1 pz:1 nz:1 mutate resample\n  real u -1..1 init uniform mutate gauss 0.2\n  real v -1..1 init uniform mutate gauss 0.2\n  real orientation -3.14159..3.14159 init uniform mutate gauss 0.3\n  real scale 0.6..1.2 init uniform mutate gauss 0.1\n  choice reflect no:3 yes:1 mutate resample\n  choice terminal no:4 yes:1 mutate resample\n}\n\npart neuron {           # neurons local to a node, replicated with every block of it\n  count 1..3\n  limit 6\n  add 0.02              # per node\n  remove 0.01           # per neuron\n}\n\npart global {           # the organism''s global neuron group\n  count 0..2\n  limit 4\n  add 0.02\n  remove 0.01\n}\n\npart input {            # weighted inputs of variadic neurons (Sum, Product, SumThreshold)\n  count 1..3\n  limit 4\n  add 0.01              # per variadic neuron\n  remove 0.01           # per input beyond the type''s minimum\n  real weight -2..2 init normal 0 1 mutate gauss 0.3\n  choice kind constant:1 sensor:3 neuron:3 mutate resample\n  choice scope self:4 parent:1 child:1 global:2\n}\n\npart effector {         # one per joint degree of freedom, driving its motor\n  real weight -2..2 init normal 0 1 mutate gauss 0.3\n  choice kind constant:0.2 sensor:1 neuron:4 mutate resample\n  choice scope self:4 parent:1 child:1 global:1\n}\n\nneuron Sum 1\nneuron Product 1\nneuron Divide 1\nneuron SumThreshold 1 {\n  real threshold -1..1 init uniform mutate gauss 0.2\n}\nneuron GreaterThan 1\nneuron SignOf 1\nneuron Min 1\nneuron Max 1\nneuron Abs 1\nneuron If 1\nneuron Interpolate 1\nneuron Sin 1\nneuron Cos 1\nneuron Atan 1\nneuron Log 1\nneuron Exp 1\nneuron Sigmoid 1\nneuron Integrate 1\nneuron Differentiate 1\nneuron Smooth 1 {\n  real rate 0.01..1 init uniform mutate gauss 0.1\n}\nneuron Memory 1\nneuron Wave 2 {\n  real period 0.3..3 init uniform mutate gauss 0.2\n  real phase 0..6.28319 init uniform mutate gauss 0.5\n}\nneuron Saw 1 {\n  real period 0.3..3 init uniform mutate gauss 0.2\n  real phase 0..6.28319 init uniform mutate gauss 0.5\n}\nneuron Constant 1 {\n  real value -1..1 init uniform mutate gauss 0.2\n}\n','\n',char(10)),'9ee18fb2fe83bbff3406ae186c953b4f',5,'forage 0.1.0; engine 5; ode 0.16.2 (ODE ODE_EXT_trimesh ODE_EXT_opcode ODE_OPC_new_collider ODE_EXT_threading ODE_THR_builtin_impl ODE_double_precision); math SLEEF 3.5.1 purec u10; compiler GCC 12.2.0; flags -O3 -DNDEBUG -ffp-contract=off -fno-fast-math -mno-fma -mno-fma4; target x86-64; cpu AMD EPYC (sse4.2 avx avx2 fma); glibc 2.36 (libm variant fma, not used for results)');
CREATE TABLE runs (
  id INTEGER PRIMARY KEY,
  experiment_id INTEGER NOT NULL REFERENCES experiments (id),
  repeat INTEGER NOT NULL,
  seed INTEGER NOT NULL,
  seed_organism INTEGER REFERENCES "organism_rows" (id),
  generations INTEGER NOT NULL,
  UNIQUE (experiment_id, repeat)
);
INSERT INTO runs VALUES(1,1,0,4,NULL,3);
CREATE TABLE generations (
  run_id INTEGER NOT NULL REFERENCES runs (id),
  generation INTEGER NOT NULL,
  food_seed INTEGER NOT NULL,
  food_offsets TEXT NOT NULL,
  PRIMARY KEY (run_id, generation)
) WITHOUT ROWID;
INSERT INTO generations VALUES(1,0,3745662541957259127,'[[[3.9305813238605998, 0.15885551220971905], [4.17610442716862, -0.11738203558831027], [3.8492286166970544, 0.023466465261120784]], [[-3.8943282210851593, -0.11374238715811127], [-4.1302076835568755, -0.13846207971878602], [-3.874434376357521, 0.029740460781353274]]]');
INSERT INTO generations VALUES(1,1,4604568144557313676,'[[[4.1286617287462075, -0.0708202034134687], [3.8205646435975806, -0.15112959107061463], [3.8579470397598783, -0.0430983244631058]], [[-4.134468202302723, 0.16923047149084902], [-3.963668240719853, -0.11191157043225237], [-4.087030952495619, 0.01657191595874465]]]');
INSERT INTO generations VALUES(1,2,7763566218257084795,'[[[3.9396414470299757, -0.17704061861647413], [3.89024824010075, 0.17079923176910478], [4.162728073518174, 0.012349492430446585]], [[-4.040546328785166, -0.054181753398040135], [-4.0460931619500835, -0.18927154968626042], [-3.978089156497711, -0.09964140497644128]]]');
CREATE TABLE population (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  slot INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  PRIMARY KEY (run_id, generation, slot),
  FOREIGN KEY (run_id, generation) REFERENCES generations (run_id, generation)
) WITHOUT ROWID;
INSERT INTO population VALUES(1,0,0,1);
INSERT INTO population VALUES(1,0,1,2);
INSERT INTO population VALUES(1,0,2,3);
INSERT INTO population VALUES(1,0,3,4);
INSERT INTO population VALUES(1,0,4,5);
INSERT INTO population VALUES(1,0,5,6);
INSERT INTO population VALUES(1,0,6,7);
INSERT INTO population VALUES(1,0,7,8);
INSERT INTO population VALUES(1,0,8,9);
INSERT INTO population VALUES(1,0,9,10);
INSERT INTO population VALUES(1,1,0,4);
INSERT INTO population VALUES(1,1,1,10);
INSERT INTO population VALUES(1,1,2,11);
INSERT INTO population VALUES(1,1,3,12);
INSERT INTO population VALUES(1,1,4,13);
INSERT INTO population VALUES(1,1,5,14);
INSERT INTO population VALUES(1,1,6,15);
INSERT INTO population VALUES(1,1,7,16);
INSERT INTO population VALUES(1,1,8,17);
INSERT INTO population VALUES(1,1,9,18);
INSERT INTO population VALUES(1,2,0,14);
INSERT INTO population VALUES(1,2,1,15);
INSERT INTO population VALUES(1,2,2,19);
INSERT INTO population VALUES(1,2,3,20);
INSERT INTO population VALUES(1,2,4,21);
INSERT INTO population VALUES(1,2,5,22);
INSERT INTO population VALUES(1,2,6,23);
INSERT INTO population VALUES(1,2,7,24);
INSERT INTO population VALUES(1,2,8,25);
INSERT INTO population VALUES(1,2,9,26);
CREATE TABLE selections (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  slot INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  method TEXT NOT NULL CHECK (method IN ('elite', 'roulette', 'tournament')),
  PRIMARY KEY (run_id, generation, slot),
  FOREIGN KEY (run_id, generation) REFERENCES generations (run_id, generation)
) WITHOUT ROWID;
INSERT INTO selections VALUES(1,0,0,4,'elite');
INSERT INTO selections VALUES(1,0,1,10,'roulette');
INSERT INTO selections VALUES(1,1,0,14,'elite');
INSERT INTO selections VALUES(1,1,1,15,'roulette');
CREATE TABLE run_ends (
  run_id INTEGER PRIMARY KEY REFERENCES runs (id),
  generations INTEGER NOT NULL
);
INSERT INTO run_ends VALUES(1,3);
CREATE TABLE seals (
  run_id INTEGER NOT NULL REFERENCES runs (id),
  commit_index INTEGER NOT NULL,
  tables TEXT NOT NULL,
  digest TEXT NOT NULL,
  chain TEXT NOT NULL,
  PRIMARY KEY (run_id, commit_index)
) WITHOUT ROWID;
INSERT INTO seals VALUES(1,0,'organisms=ba37bdfeb84b9ee331bfc2bf8c773d4f;mutations=0a73a6c8ecff49e795b52ce2e36f9690;rejected_draws=0bcad204f67e9f7714fbac3d9c47745b;population=97b5b0cd06b3a16c46c10219868987c0;generations=764dc035ca2097eaec76b485b105b1de;','4b2cc995a0184aef62f0a35194abced2','317a65664bd5f3d5c09bc4eaed881e7f');
INSERT INTO seals VALUES(1,1,'evaluations=3900306ea1d7375b8aba135e242cb4b3;simulations=97c312c3cac68e09c4679df2730c5ebc;selections=ab8e0275287955e5db059741fe9147db;run_ends=a3bad1107d53ed9749d8de9294625ed2;organisms=b9487e30469f7f9d3b99f5f7a82ee90c;mutations=bb257aa88d967158a5edfeae1b0211c3;rejected_draws=07ed8bcdfc0bee555ef416ba1d9e3ab0;population=5e1cf6245ed79a1c3ca6708bdba3bc3b;generations=be674b24dcabae4a87be2da388010fed;','29f69c6dc72215131a71622142680e88','98803b9fc2b346c72346906c9d621292');
INSERT INTO seals VALUES(1,2,'evaluations=6d77295036939750d973a2dbf453f369;simulations=572bad2040d447fa72c42921221b8173;selections=7f447b273bf446fea21ca102185b0cef;run_ends=a3bad1107d53ed9749d8de9294625ed2;organisms=b444dd4a7ce29917552f87e30e604761;mutations=73e2eddc86f48bd3d18e0c1242754345;rejected_draws=30e37c1e552ff05e3913802b58af56ca;population=7c4c722e570901d675dd980e9ceb0abb;generations=043997cc1112b9188498d85888f84ad3;','5995859cce0d10cc986e7e2038533bde','099c9531fa41080573913ed1b7e76047');
INSERT INTO seals VALUES(1,3,'evaluations=7eeaf765b59b65af9d70351b093c8b52;simulations=199113de9479abaaadf273a1fe2f525e;selections=518953545ec190ebbb2ca0f7213ea81a;run_ends=19c90dbbc52ad4cfbcb3895eab02af52;organisms=5b95f64d29383b461a7070b14d5e44c3;mutations=0a73a6c8ecff49e795b52ce2e36f9690;population=3c8c6294b688c5085c933d360a6854ff;generations=badd152d13178b75f48fc92056d39bc1;','3cbd91b9c39f3527d1ce3ccbc3d1c935','aeb9500643d87a03b606db9fa6b5da8d');
CREATE TABLE key_candidates (
  experiment_id INTEGER NOT NULL REFERENCES experiments (id),
  validation_seed INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  run_id INTEGER NOT NULL REFERENCES runs (id),
  foods_absorbed INTEGER NOT NULL,
  first_food_success REAL NOT NULL,
  approach_speed REAL NOT NULL,
  rank INTEGER NOT NULL,
  PRIMARY KEY (experiment_id, validation_seed, organism_id)
) WITHOUT ROWID;
CREATE TABLE key_organisms (
  experiment_id INTEGER PRIMARY KEY REFERENCES experiments (id),
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  chosen_by TEXT NOT NULL CHECK (chosen_by IN ('ranking', 'hand')),
  validation_seed INTEGER NOT NULL
);
CREATE TABLE maps (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  kind TEXT NOT NULL CHECK (kind IN ('map', 'conditional')),
  resolution INTEGER NOT NULL,
  timer REAL NOT NULL,
  settle_time REAL NOT NULL,
  absorption_radius REAL NOT NULL,
  first_x REAL NOT NULL,
  first_y REAL NOT NULL,
  engine_version INTEGER NOT NULL, context_hash TEXT,
  UNIQUE (organism_id, kind, resolution, timer, settle_time, absorption_radius, first_x, first_y, engine_version)
);
CREATE TABLE profiles (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  foods INTEGER NOT NULL,
  trials INTEGER NOT NULL,
  timer REAL NOT NULL,
  settle_time REAL NOT NULL,
  absorption_radius REAL NOT NULL,
  seed INTEGER NOT NULL,
  engine_version INTEGER NOT NULL, context_hash TEXT,
  UNIQUE (organism_id, foods, trials, timer, settle_time, absorption_radius, seed, engine_version)
);
CREATE TABLE profile_trials (
  profile_id INTEGER NOT NULL REFERENCES profiles (id),
  trial INTEGER NOT NULL,
  absorbed INTEGER NOT NULL,
  PRIMARY KEY (profile_id, trial)
) WITHOUT ROWID;
CREATE TABLE profile_rates (
  profile_id INTEGER NOT NULL REFERENCES profiles (id),
  k INTEGER NOT NULL,
  success REAL NOT NULL,
  ratio REAL NOT NULL,
  PRIMARY KEY (profile_id, k)
) WITHOUT ROWID;
CREATE TABLE record_seals (
  table_name TEXT NOT NULL,
  row_key INTEGER NOT NULL,
  digest TEXT NOT NULL,
  PRIMARY KEY (table_name, row_key)
) WITHOUT ROWID;
INSERT INTO record_seals VALUES('experiments',1,'05d1718f1ad0edb8b66b170479e4fe19');
INSERT INTO record_seals VALUES('runs',1,'749b9e564d0b70fc21e4034afd837f2d');
CREATE TABLE knockouts (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  food_seed INTEGER NOT NULL,
  engine_version INTEGER NOT NULL,
  context_hash TEXT NOT NULL,
  fitness REAL NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  trajectory_hash TEXT NOT NULL,
  UNIQUE (organism_id, food_seed, engine_version, context_hash)
);
CREATE TABLE experiment_plugins (
  experiment_id INTEGER NOT NULL REFERENCES experiments (id),
  name TEXT NOT NULL,
  version TEXT NOT NULL,
  file_hash TEXT NOT NULL,
  components TEXT NOT NULL,
  PRIMARY KEY (experiment_id, name)
) WITHOUT ROWID;
CREATE TABLE executions (
  id INTEGER PRIMARY KEY,
  execution INTEGER NOT NULL,  -- the id of the execution's start row
  event TEXT NOT NULL CHECK (event IN ('start', 'end')),
  command TEXT NOT NULL,       -- evolve, resume, stages, merge
  experiment_id INTEGER REFERENCES experiments (id),
  shard_index INTEGER,         -- evolve --shard I/N: this store holds repeats r = I mod N
  shard_count INTEGER,
  evaluator TEXT NOT NULL,     -- local, mpi
  ranks INTEGER NOT NULL,
  threads INTEGER NOT NULL,    -- per rank
  hosts TEXT NOT NULL,         -- JSON array of host names, rank 0 first
  machine TEXT NOT NULL,       -- rank 0's CPU and C library
  at TEXT NOT NULL,            -- UTC, ISO 8601
  evaluations INTEGER,         -- end rows: evaluations this execution computed
  wall_seconds REAL,           -- end rows
  outcome TEXT                 -- end rows: completed, stopped, failed
);
INSERT INTO executions VALUES(1,1,'start','evolve',1,NULL,NULL,'local',1,2,'["vm"]','cpu AMD EPYC (sse4.2 avx avx2 fma); glibc 2.36 (libm variant fma, not used for results)','2026-12-20T07:54:33Z',NULL,NULL,NULL);
INSERT INTO executions VALUES(2,1,'end','evolve',1,NULL,NULL,'local',1,2,'["vm"]','cpu AMD EPYC (sse4.2 avx avx2 fma); glibc 2.36 (libm variant fma, not used for results)','2026-12-20T07:54:33Z',30,0.49328351100000000784,'completed');
CREATE TABLE genome_rows (
  id INTEGER PRIMARY KEY,
  hash BLOB NOT NULL UNIQUE,       -- XXH3-128 of the canonical bytes, 16 bytes
  size INTEGER NOT NULL,           -- length of the canonical bytes
  reference1 INTEGER REFERENCES genome_rows (id) CHECK (reference1 < id),
  reference2 INTEGER REFERENCES genome_rows (id) CHECK (reference2 < id),
  reads INTEGER NOT NULL CHECK (reads BETWEEN 1 AND 64),  -- genomes read to unpack it
  data BLOB NOT NULL               -- zstd frame; prefix: reference2's bytes, reference1's bytes
);
INSERT INTO genome_rows VALUES(1,X'6d59093ca8a27f6306990069751db1c1',624,NULL,NULL,1,X'28b52ffd0000c50e00841846474e4d0102000000e8bbd327c6b7d83f61a68b954344d63fb6a2a50fcc83d43f00d0e4f31393dfbcbf25ffe71caaafe03f302d66ae539ae7bfa2cf91a49fe6e13f0300000001fc87d9c2d0f3e43fd01c97498692e13f6cea9b41d1f4fa3fa394a09b54f3f23f01000502020056de52e96bd1c2bf0a010359cd69774585b9bf3947db334aa7ca3f0100406de0b56a58e93fa4ee19cc719fed601b9e3b9fd8f0bfbf33678b8ad03f022211d1884122e9bf2325c4b1c129e3bfdadc5c74a89bd63fcda1e5330aaeed3f8678e08f6f4dc83f0170847358fe90cfbff5bc473619d4f13fa27a22cbfb05f2bfc5c7ecae0e16bb3f01000005580213e78ad2e73f26760e0a46d4eabf4c943707eb18f0bf9ad0a3b67363eb3f00f4ffff092845e93fa0d379d1b3ffddbfa84574d5d8f5eebf73d9db370f54e93f004c2a53888ae0e53f11a8a7b112c555f23f0b00000084ef61f6e7a5f6bf6965358f1318bb3f02034ea4cb2095ced10301c0a306fc456dd63f9986f228e173be2bedf902009bd13f01e38862d7beb5ebbf1f2030028310233b967270c4306e912849c280a0fa861e64cc58b03157c680bd2c109cf6b6397e41d36246dd515a4926acf3fecd4201da01bee318d2850018075f0887bd8739b0be92b7fef82d66');
INSERT INTO genome_rows VALUES(2,X'3c033222c0fe6f3d825959dd4472fff8',808,1,NULL,2,X'28b52ffd0008c5130054218cadfff1a5c8ee3f58c91bfeb5afc03fc2c8057cc595dd3f006482c44b7ba6f7bff26faba6fe73de3f04e01a632c82ddbf2927e61e3b5ad302cc93d30d9be0e5bf80f17e895030cb3f100891786f52f93ff97b85284b9fe93f04b477d35676eeea3fb48f417564a1edbfde0f3523a536ffbf84c5316df63bf13f8e17e836d9c4eabfcc97a8e2369cd6bfa50ba8a50a7502c03f234fc224c1ec3f011401020000006886a8e57739e53fb5b7b179b269e7bf0301207a36790d76ad3f02ef0e79265542bf3f013f694fa16494f8bf071d134da08768d82f1433751e35fb3f44f53b10794ecbbf3184451a84e8f7bf6c70bb7396cce33f8f934cdf045ae83f32432c3edd27ef3f01ce9d575fa1bcf5bfb42778c0c213f13f75117d01ca78e4bf56e3a965ad29c03f020ea0083995ade23f84ca616861a5eb3fc01c28fcd04605405c8e1148799ee704ec0aaefc417ad6bf8058001dec92bbbf957a5b8f2a4cffbff501a88104abe43f010001011d4322b997caeaa7f5cf35a402f23f950b4c46e6f6c43ffa6a77329af3c03f0ffecf0310bbe93f3a8829120b9be13f0075302b888274f0bfe038d0b7dfb9e63f2489d1800349dfbf34e5f59158cab08f7c69b6cccf3f78bea1218585d9bf6e9ff0098768034063596836e815f115025a21cdb30d6ce93f9ceb95932f061540030015e50e61b8a0dabf028b4d5e6277ede945f4d7100e2cec0e1bf70e4e4a70d2bf0b02a9d073d58ed6bf23081020674acaaa31af45ce9b3c809773c1c04dd37c9c506c8e68d8b05036925bdfb9dc22a4a2f4fdb6104097fe056ff4455db82533948bb166d194727107d1d5c347e0c9ba0a8c8b99820635919eed256af40230efef4800fe51108231870b20');
INSERT INTO genome_rows VALUES(3,X'af3a23f716c026cf18e4df06ed01a6d3',505,1,NULL,2,X'28b52ffd00088d0b006413963100fbc08bda3f5d5607e7b5cae43fe1e290196c99e23f00433f1396e2bae6bf629eefd36fd1d53fe67757919c70e5bf50206e62f742e13f028050299c5a0ea0bfa8a01898b6b8d2bfa4c23142134a074086ec1aa0dbd1f1130101f0228833d1dc3fb64572220b2ee2bf1502bffb81648b7ef23f17c7c1505cf50b401d035ba3d029fdbf0600020a9235fff2aac3bf2baa3d64f5fce43f00c0020278110adb8899e43f5a06df20a2f8da3f8fee4314557ac03fcef903a8aea5e03f014440dfcbe25eebbff71fdc10b64af73f10c6ebea6ea0c1bfc667f10ce9a7f00340eff536c352a23f4c5ba75371fdef3f1c42b15a7e6001c00929a055d4d7eb120001ce5736b60ca6eebf0f0147ac8d924072df3f140002ca296b6d265fd7bfefd65d826f1aeea5e73c8d06caedda07ec24f50ed6bf0000000015209082092e9a7b523026636a97d986ede21f10b60ed236c7a1e08c007539b120f4006e5eab656d1855e1e5521e7b26fb2cb84ee530a74841');
INSERT INTO genome_rows VALUES(4,X'ff9daf3a2f281b3ef0be954296fec8f1',926,1,NULL,2,X'28b52ffd0008751500f4234a34d79b7c71df3fc2378d9a6154cb3f00ccba295c57e13f00623ab8ae574bf0bfb28fbbb60ecdc13fb8722cc5452dc1bf86d6cbe3ef83f001f876209f9c6ec9bfc62d77d00fd4ee3fb418a2acd1a7f33f083cd665772fef02d8c796d396dee9bf0037f46e2fd183bf8ab2c6d4c2d408c06fa4abc5b06df13f001028a62da10376f03f02000244669381f334db3f0200c03bb06e1f71a6a03fb021b4c537b3e83f78ef6dcf1353eb3fa49fe98f5d85d53f952e8e8f2d04ed3f01ac06d8612fd7f3bf3a5f96e05cd4d83f1ddbd0d68529f2bfeb0a086cf790f505fc6213a99e77e8bfe428196815cfee3f22facfaf0c0401400e9a32edfd1aed3f029874054b2f6cc8bfa477e58e9015ec3f44681cc8d159f13f153f30321531e53f00dde0a80b2072b9771e34c87f10d0bf63a8bc086568f10300004002924b7c33f770d2f40e635dc940e8bf419f56fcd47ad36e8d508757b9f9c8f100b8bbaad9bf8cf6974bdf07d13f75b56a53faf8ec3f94638bb9f7efe23f014a9acc10adf3f4bfb60659a0dd85da3f78be85a6047cc5bf270ff8cbda46f30458c461d034b1c1bfd0591d454f51babfc84ac2d235caf9bfdde936e8f3e4f203d41ab4b752c1ea3f7ed110aaacf5ecbf204696bd655afa3f0508f40e213ae33f01001301950073f0138de9020112cc69885621e43f0701009401ce3fedb3e4f4c3b25e9cabefa06409a3f9ecdd728858480467d91502bb26db5f66b50040670bf1e8e935174001e63eabed9fe9eb3f16021d1ab50bc46cff3f69e526725474f60000abcdf82b5c77f23f29284002232853640f1028a3d40c6d38062585a3a2c516b8756a03b373310b62e1feb41c76a5ceeec390f82100805fb169bc9d8a99231cc7660b6e7b1d172c86933435bc65cdceedad21708b9744e2e703807f60b2192bbca0417398c363a7bf32187ca01f4e89200431675a20');
INSERT INTO genome_rows VALUES(5,X'81e93472f683e326795bb1d36a005ab8',796,1,NULL,2,X'28b52ffd00083d1200541eead8e61e9e9ce93f1054404ace6abd3f80646d59e026df3f001436dbcf8f7cf6bfb4714f130f85f43fc06c6495162fd0bf1bbfe4f7e8dee104ae5ea4c009cbe6bfd0cd01c0d2fcdc3f92b2764a7469014037d5bdc429c9f13f01035ef0818b1f4fe63fd01bb4e8e80bc9bfb0edc3249dfdedbf2a16817f35d3e305b8090bf8bd91f53f01000261de0e3c5276e1ef2d5837bc92ed00400261a36fdf6f08ea3f02e89e6e144441e1bf3d129ee8abfed13f02e357389c09d6ddbfe5062e6b0f2fef3fe99eff12d974e33fdc09c354becbdc3f003c55585e485ed3bf71d890838c5cf23fa835b1568ff2f6bf8378b7492883d53f0202a84d275bf50bc83fea8923484012e13f90b0a3d91556e63fb58e8b0d0c60ee0e62631d013cbbd0bf01abcd2e405fd6e83f9939c09a0aafe1bf499b2619c597e43fd35325d438d3e33fefce2d193e00e33f00d802dfead863ddbf9c432daa5cd5f33f9009d51ecd2adabf9be9698db562f600b4d04483fc62d73fdc810cfb719bdfbf6c97281aa756fd3f3f63ff437bade93f14000277ef092f05e8e53ffa5105809099e43f0f3f1b1a1c170be2bf13017825a778164fdb3f016eb0d37fb8c4ba5e18b2d6bca7c04466cde8cdcef81602af2874149bb8ff3fcce01fbe02a01640a3d8fc3ef9d0f6bf0c09ff2f6f9e99e0bf232050023164c8ee015d77c76864e0a52c1642f0d9d431cc6d1e61a0ba9c7d8b71392e960f0458e1c4f6d9bc2a0e35fd0211e64f1604a6b3a92df2ae763c145966c5b3b82daf11c80611998503d0d4ca61889b0be753edc3a93a108c98732120');
INSERT INTO genome_rows VALUES(6,X'f85494a67e484d97d6003ae7c01f1dbc',869,1,NULL,2,X'28b52ffd000815150044230d0be62589ace83f0af3d7da4d4fde3f8c156762a49acc3f015e8fbcfa6899e5bf08d2412a94e9c93fe4c2c4bf08cdf1bf343e5041f88be204e037c63a1c00e1bf80445ac61347b8bfa8f2a492eb24d0bfc8c653515cafe73f011c94d418c315de3f1aa96dc02c9ee33f5a4ce6cf8f26f1bfaec6d8a76f42ed3f0100df04d625738ebf209f4f56ddd9d2bfab189724c109f9bfc508b9ac95d2e5170154d4137ccccce8bf0e0001af33b334b5d1ecbf02000203c3439ec272e13f8db4c5f1d935c6ec0833e205f1c2bfb6c3ccdb0198f0bf35e0b89c4a5cc33f584037b0b515ca3f84b26354da84e03f0108fe7419f22ad4bf058aafb16ab9f63f222863df6c44f5bfffb6d0985220cf013091e858ea6cbe3f009e38ac2d42623f411566b7073a08c0fca854b40459ea3f0180e0caeb6e00a7bf58a7443f1c80d83fd7f4dec1c38df5bf71bb65eac459f21502b520789477580140620e34eb0bc5d33f65d9b65bd413d5bf118b3e7d8fe3cdc4bfe4b0d19c76adcec0ea6bd2eea7fdbf151cc4605830d03ff840011a9fe4de3fc6d9fc1c17b7e23f0115d3336ade43e3bfd7c469a0d711ed3fd00e212f43ffbdbf82698ed300d3ed6e1d809126e1e13f7ae9751e2817eb3fb85b16ad11e0d0bf060a4797e675f13f0228d3c720e8a9e43fb453adab228fd33f54c77a229d53e0bf412f5e2bfa7de6df2e88393204d33f0f507607f165f9bfcc9aaf9b4981a5bf0273def6780ddbf22c4d2fca06dff016021288f1f75fd6f23f8450565ab98fe51a1732e5f229f13f28283002620c99c21e1028e45c40c5d80da0387795d2d20102cb10923c65380594a5740ce200b79b07c1fe0c0c780906602d44c70e1792606b83000f9b13429edbc1708521598c0081a6684d79a9a719f9b39017875beae056043df9216a7c52c1ef2fc0c61e841b73260202');
INSERT INTO genome_rows VALUES(7,X'e62e701855c33c1c1ac195bc64f6b75a',438,1,NULL,2,X'28b52ffd0008bd0a0024127b5ed472ac12e33fae8f1edc797ae43f2d344d0d813bd13f00ca77cbfc3fd9e4bf7868558b5ba8f23fb6437a5d7a93f3bfa28888125778d73f01044a2a518d48f4ef3fb042bc3040ecb43f183695bc174fe9bfefe2944709c3e41301f9258952aec0c602021878fbb6f7e6bff1c7e5615628e63f8303a8f11a89e43f5439877a3113e03f2e83b8a95b72d83f747d77c9f5c5e83f0154a84bdd7cd1f1bfd9ad2a71fc46f03fd028d6e6d7b4b9bf64a786155214d902344dd4577ea8d63f7c92145518faefbf4050e82cf7d4a23f589e3e4defa3f13f0500a2122337bb783f803e6ec5055a8a3f0c38a5b38530f6bfaad9d05676a5f23f02b6c23a116057f2bf480a5f5f8e57e1bf0bef37cdd08a27d88d63aca71ebcd4727079c21d67c73f000000001200c76b4cff32c30550419853b39c621b32a5dc5481bc28353c30409ca104fb490657d9669e1106c490985a9928303ba7106b');
INSERT INTO genome_rows VALUES(8,X'5614b7a1008ee6cf64fa9479cc8576e3',567,1,NULL,2,X'28b52ffd00084d0d002416980affd72155e43fc4998134c6abd13fcfa01308ef19d13f01b28224471be6f1bf2c2ec460d7e4f13f059a8c0b998ce4bfd0c653f3fbeff2044ea618c582d4e9bfd882756a5f84d1bf33af76bc8a69f4bf6af44972c6eaee03028105b44a34e8bf6caf869a3e95d93f9b97f5786e1102c07ca8b2ac3da9f0f9ca1dc6b50fee3f262e5e3fb3aee020b6b98613a4d4bf1701805e458999bbb63f0f0001eb429d8139fafd3f02459c694f4767f553a6957f4fa3c63ff8f6195e5c91e43fa86cc49c0baee43f5a74bdb8f257ea3f01762f4aead570f3bf08773590e401d03fdff00444af30f1bfea260a94b340f40588e5e0fc7117ef3f7048a5b09466b9bfb0051a3d813bc33fc2902ef8f03deb3f000120b9f8b2c8d8ae3f1e0a314d937be23f2cfe7f10e3eef43f1e2fd76d0357f106000209adaa651e11de3f5aacea66e4c4e63f888d73b3807edcbf846aeafa91b0e60d1fc0458d506cc0bf0f218730bb15f2ebbf192050c24254f6cb019c0b0c676a7ded35935e904b0139199853e91950c827cfea17b700c05c9b3f995d5c9c6637b42118c16c4a58d65821481cc0f9a1ece19407e6143608');
INSERT INTO genome_rows VALUES(9,X'307d7d329a23fe145b6bfb262dfec4b6',523,1,NULL,2,X'28b52ffd0008950b0044126b3f31803b38cf3f2c564b3cd7e4ea3ff4fbe57c0653d83f00f82c9c2ed806f0bf9f60f0b7d712f03f2859dddb0595f1bf2455d3b327bbdf3f0100b031b84b7dffccbff02413c353d5c83f30dea06092ffcfbfa25b7a95998ff12c95363425c0e63f9d7339870be6eb3f7246a1596037eabf12e0d5546e93e8bf13018386f8ac269fef3f014001329c52350416c5b76a595a0516c1bff3ec497c2e50ee3fba0ecb9e9b68e73fc6d0917a43ade93f013044511508e4d7bfa36fbe9b4e07e53fd92cbccd15dcefbfacb097e4fee9f5057aa8eda2b4b9e03f200a4aa85577a6bf48fc4f20156afb3ffdad9bfe2d16f23f28171244f479d03f150258355f5fb855ea3fa4623b69dd6b02405aaea937bd66e93f532d73557d5efcbf140002e0f411ff9301f13f1c002801ce8a013f0498a1375d5dc06540406c8e4236c3ac8260b8e6ae209b9d998700c0c12ae69698dd848290855fb848051667717e49969968816182b166471e19002c2b3f0506e6142208');
INSERT INTO genome_rows VALUES(10,X'e5a6474b3ec764d5b18c8b5f2141fbcc',611,1,NULL,2,X'28b52ffd0008b50f00b41a80d1fe1005b6e83ffa4bd6ed78eac63f9560b2fe1255ee3f00b02fb5a832b7babf7523808e473bed3f4e1598e2b092f2bf1505c419a284f2e095d4c5a4cbc33f8a7e2c0c6331ebbf609432ca72aa0340847bae863c66e83f046ea3bc9e182dee3f1ac1b578ac8febbf0080e707200e03c0c44cd8dbb5fef1010327e2b9d4fec4d9bf01023f083186b37beaae394f55427ef83fde4f87ca6c6dd63fe0586860bc07ba3f885eb5218691ea3f00f04d73648d9bc5bfff8ee5585dece03fb575911ee077efbfe9243eb6feb3f13f0204f818b8e10275ee3f28d4f2def269cf3fd405cc872315e6bf90dcd94ddbc5160276e94fa9cc17eb3fd72bdb3eeb2aff3f79f2044fef9eeb3f97cc9c5d6748f5bfaacc2754c22be43f0809fe9466d8d83f2ec5cdfaaf7aef3fccabb17b2ddbbc3f01e8e85c2158fce9bf4fb1356251efe53fbcf1bfc7a688f0bf8d8a949fae8cf43f01006a5c1795113be13f605826f0f591aabfbadf0ffc55cc01c0da6f46211ec2f23f010102908fe03c5dc9ce3fc043fb94306be1bfc0dc248c5b30a43f56ece2552662ea0c0171e9bcce86cfd1bf0202264d852f04ddc040000000001a0078065233666509ba0c39553218c426c9c01241719978416c4e562cb7d840aad850caecbec4baa0bcc6d42c5b940810d0d610d42423406fe507a7f315bb00ff281042c49c4b0001');
INSERT INTO genome_rows VALUES(11,X'448aa4d058b1cabb7cc9dea0bf8266ed',1496,4,10,4,X'28b52ffd0010d5010090061301d0764d112cbae13f010304050404050da0b078ef0140e326ed06b1dd34a67ed25048d47c744a482a527fe14834c14ffd0b8e2ab4f04b');
INSERT INTO genome_rows VALUES(12,X'e2e9e9c3824591622cb2235263fac83a',611,10,NULL,3,X'28b52ffd00087d000008f00300db664409c360b0cda40208');
INSERT INTO genome_rows VALUES(13,X'937d645386e3a7b67d1390437259deec',949,10,4,4,X'28b52ffd0010450100480401000202000000000b8080ef1540113c21410a6c9a1aaf99a7e10dd7459266a943a0cc08c207');
INSERT INTO genome_rows VALUES(14,X'fd7913b262eb054c84f29eeffb758fac',651,10,4,4,X'28b52ffd0010850000100301030064944d5102ea3998514510');
INSERT INTO genome_rows VALUES(15,X'4316a31acf5a737dfac40fb122e04320',796,4,10,4,X'28b52ffd0010b5000020000001000500d05e3305024e0436a4b8d81e5a1541');
INSERT INTO genome_rows VALUES(16,X'a5e633d6ce75ab1bb0fcccf24b8af772',796,4,10,4,X'28b52ffd0010bd00001001020600d05e3305010347c1002cb8f9227b68550401');
INSERT INTO genome_rows VALUES(17,X'd794daea2ebaf685fdebebbd1d4fbab1',611,10,NULL,3,X'28b52ffd00088d0000386b7660118850e4020050403533850002');
INSERT INTO genome_rows VALUES(18,X'03f798f6bdfe18c4fb32e6a997b727e8',611,10,NULL,3,X'28b52ffd00089d000040728df175b2a1ffbf0200d240e581194a0401');
INSERT INTO genome_rows VALUES(19,X'173c48777f3691a0aafbe6b8272aabb3',964,15,14,6,X'28b52ffd0010ed00002804030503000880e03ec013c705baaf25359207d311508501f5a32078');
INSERT INTO genome_rows VALUES(20,X'65fa2ae59352b649de0c144f3b436b56',1434,14,15,6,X'28b52ffd0010450100480603030304050304050ba0703e80f391078fcea81f0ef58793ca070640c94dc109a2aa8e845802');
INSERT INTO genome_rows VALUES(21,X'c5bd76a2b961514418f9c5f4b6154a2b',860,15,14,6,X'28b52ffd001055010068040103020232b35bdb03d603030ba0d07877b0f3f1e76b522c8d46255111bdf6a8d22ee5c38f02c101');
INSERT INTO genome_rows VALUES(22,X'44737ac0801eaae237264e6c7e088d76',1434,14,15,6,X'28b52ffd00107d020054020605f2e673e161cff0009bfd18651ea8f1506324cab24ec603046e861bf0f921090503040511a0906eee0190b30bdb8fce283d39d49f6729b49f87080088a847dbdd00d1b9d32c3500e148682a');
INSERT INTO genome_rows VALUES(23,X'72254df54460a0c0d3408c1cace70c94',796,15,NULL,5,X'28b52ffd0008250100a8718860bbfb14c3fa1ade152b4ce548a250f207d0e504000426b30394f106aa7d9c0510');
INSERT INTO genome_rows VALUES(24,X'480c0cae4160202028196cf39d197386',796,15,NULL,5,X'28b52ffd0008650000000340006240c10afb511501');
INSERT INTO genome_rows VALUES(25,X'97ba67646caebd9f6406ae319b42aa32',611,14,15,6,X'28b52ffd0010650000200000000001005c1c550208');
INSERT INTO genome_rows VALUES(26,X'39687e180dc0afaff02a8ca30e864fc2',1169,15,14,6,X'28b52ffd0010250100300504020303040aa0f03e60f3ed018792f4074d54c63e8942c37aa1edd330d41f051402');
CREATE TABLE IF NOT EXISTS "organism_rows" (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs (id),
  birth_generation INTEGER NOT NULL,
  birth_slot INTEGER NOT NULL,
  genome_id INTEGER NOT NULL REFERENCES genome_rows (id),
  operator INTEGER NOT NULL CHECK (operator BETWEEN 0 AND 4),  -- random clone crossover graft seeded
  parent1 INTEGER REFERENCES organism_rows (id),
  parent2 INTEGER REFERENCES organism_rows (id),
  rng_seed INTEGER NOT NULL,
  rng_purpose INTEGER NOT NULL,
  rng_run INTEGER NOT NULL,
  rng_generation INTEGER NOT NULL,
  rng_slot INTEGER NOT NULL
);
INSERT INTO organism_rows VALUES(1,1,0,0,1,0,NULL,NULL,4,1,0,0,12884901888);
INSERT INTO organism_rows VALUES(2,1,0,1,2,0,NULL,NULL,4,1,0,0,1);
INSERT INTO organism_rows VALUES(3,1,0,2,3,0,NULL,NULL,4,1,0,0,17179869186);
INSERT INTO organism_rows VALUES(4,1,0,3,4,0,NULL,NULL,4,1,0,0,3);
INSERT INTO organism_rows VALUES(5,1,0,4,5,0,NULL,NULL,4,1,0,0,4294967300);
INSERT INTO organism_rows VALUES(6,1,0,5,6,0,NULL,NULL,4,1,0,0,17179869189);
INSERT INTO organism_rows VALUES(7,1,0,6,7,0,NULL,NULL,4,1,0,0,8589934598);
INSERT INTO organism_rows VALUES(8,1,0,7,8,0,NULL,NULL,4,1,0,0,12884901895);
INSERT INTO organism_rows VALUES(9,1,0,8,9,0,NULL,NULL,4,1,0,0,38654705672);
INSERT INTO organism_rows VALUES(10,1,0,9,10,0,NULL,NULL,4,1,0,0,9);
INSERT INTO organism_rows VALUES(11,1,1,2,11,3,4,10,4,5,0,1,2);
INSERT INTO organism_rows VALUES(12,1,1,3,12,1,10,NULL,4,5,0,1,3);
INSERT INTO organism_rows VALUES(13,1,1,4,13,3,10,4,4,5,0,1,4294967300);
INSERT INTO organism_rows VALUES(14,1,1,5,14,2,10,4,4,5,0,1,5);
INSERT INTO organism_rows VALUES(15,1,1,6,15,2,4,10,4,5,0,1,6);
INSERT INTO organism_rows VALUES(16,1,1,7,16,2,4,10,4,5,0,1,7);
INSERT INTO organism_rows VALUES(17,1,1,8,17,1,10,NULL,4,5,0,1,8);
INSERT INTO organism_rows VALUES(18,1,1,9,18,1,10,NULL,4,5,0,1,9);
INSERT INTO organism_rows VALUES(19,1,2,2,19,3,15,14,4,5,0,2,2);
INSERT INTO organism_rows VALUES(20,1,2,3,20,3,14,15,4,5,0,2,8589934595);
INSERT INTO organism_rows VALUES(21,1,2,4,21,3,15,14,4,5,0,2,4);
INSERT INTO organism_rows VALUES(22,1,2,5,22,3,14,15,4,5,0,2,5);
INSERT INTO organism_rows VALUES(23,1,2,6,23,1,15,NULL,4,5,0,2,4294967302);
INSERT INTO organism_rows VALUES(24,1,2,7,24,1,15,NULL,4,5,0,2,7);
INSERT INTO organism_rows VALUES(25,1,2,8,25,2,14,15,4,5,0,2,8);
INSERT INTO organism_rows VALUES(26,1,2,9,26,3,15,14,4,5,0,2,9);
CREATE TABLE mutation_sites (
  run_id INTEGER NOT NULL REFERENCES runs (id),
  id INTEGER NOT NULL,
  phase TEXT NOT NULL CHECK (phase IN ('splice', 'mutation')),
  site TEXT NOT NULL,
  kind TEXT NOT NULL,
  PRIMARY KEY (run_id, id),
  UNIQUE (run_id, phase, site, kind)
) WITHOUT ROWID;
INSERT INTO mutation_sites VALUES(1,1,'splice','node[2].connection[1].to','resample');
INSERT INTO mutation_sites VALUES(1,2,'mutation','node[1].neuron[2].type','resample');
INSERT INTO mutation_sites VALUES(1,3,'mutation','node[0].connection[1].v','gauss');
INSERT INTO mutation_sites VALUES(1,4,'splice','node[0].connection[1].to','resample');
INSERT INTO mutation_sites VALUES(1,5,'splice','node[2]','collect');
INSERT INTO mutation_sites VALUES(1,6,'splice','node[3].neuron[2].input[0].source','repair');
INSERT INTO mutation_sites VALUES(1,7,'splice','node[3].neuron[2].input[2].source','repair');
INSERT INTO mutation_sites VALUES(1,8,'mutation','node[2].connection[1].terminal','resample');
INSERT INTO mutation_sites VALUES(1,9,'mutation','node[3].connection[1]','remove');
INSERT INTO mutation_sites VALUES(1,10,'mutation','node[2]','collect');
INSERT INTO mutation_sites VALUES(1,11,'mutation','node[1].recursion','step');
INSERT INTO mutation_sites VALUES(1,12,'mutation','global[1]','remove');
INSERT INTO mutation_sites VALUES(1,13,'splice','node[1].neuron[2].input[0].source','repair');
INSERT INTO mutation_sites VALUES(1,14,'splice','node[1].neuron[2].input[2].source','repair');
INSERT INTO mutation_sites VALUES(1,15,'mutation','node[0].size_x','gauss');
INSERT INTO mutation_sites VALUES(1,16,'mutation','node[0].connection[1].orientation','gauss');
INSERT INTO mutation_sites VALUES(1,17,'splice','node[1].connection[1].to','resample');
INSERT INTO mutation_sites VALUES(1,18,'splice','node[3]','collect');
INSERT INTO mutation_sites VALUES(1,19,'mutation','node[2].connection[1].face','resample');
INSERT INTO mutation_sites VALUES(1,20,'mutation','node[3]','remove');
INSERT INTO mutation_sites VALUES(1,21,'splice','node[1].connection[0].to','resample');
INSERT INTO mutation_sites VALUES(1,22,'mutation','node[1].effector[0].source','resample');
INSERT INTO mutation_sites VALUES(1,23,'splice','node[1]','collect');
INSERT INTO mutation_sites VALUES(1,24,'mutation','node[0].joint','resample');
INSERT INTO mutation_sites VALUES(1,25,'mutation','node[3].connection[0].orientation','gauss');
INSERT INTO mutation_sites VALUES(1,26,'splice','node[0].connection[0].to','resample');
INSERT INTO mutation_sites VALUES(1,27,'mutation','node[1].dof1_min','gauss');
INSERT INTO mutation_sites VALUES(1,28,'mutation','node[1].connection[0].reflect','resample');
INSERT INTO mutation_sites VALUES(1,29,'mutation','node[1].neuron[0].phase','gauss');
INSERT INTO mutation_sites VALUES(1,30,'mutation','node[1].effector[1].source','resample');
INSERT INTO mutation_sites VALUES(1,31,'mutation','node[3].size_y','gauss');
INSERT INTO mutation_sites VALUES(1,32,'mutation','node[3].connection[1].orientation','gauss');
INSERT INTO mutation_sites VALUES(1,33,'mutation','node[0].size_y','gauss');
INSERT INTO mutation_sites VALUES(1,34,'mutation','node[1].neuron[2].input[0].weight','gauss');
INSERT INTO mutation_sites VALUES(1,35,'mutation','node[2].connection[1].v','gauss');
INSERT INTO mutation_sites VALUES(1,36,'mutation','node[1].neuron[0].input[1].source','resample');
INSERT INTO mutation_sites VALUES(1,37,'mutation','node[1].neuron[2].input[0]','remove');
CREATE TABLE mutation_values (
  id INTEGER PRIMARY KEY,  -- run_id * 2^32 + n: the run's n-th value
  run_id INTEGER NOT NULL REFERENCES runs (id),
  value TEXT NOT NULL
);
INSERT INTO mutation_values VALUES(4294967297,1,'node 2 size 0.38820805120498436 0.9837264917861483 0.11271938581346247 joint universal dof0 -0.8120537425632195 0.6854636114272042 dof1 -1.0333621790624496 1.2843462213137713 recursion 1');
INSERT INTO mutation_values VALUES(4294967298,1,'connection 1 to 2 face py u -0.19080153620862883 v 0.8776324072784871 orientation 1.084428579028569 scale 0.6622415523761186 reflect no terminal yes');
INSERT INTO mutation_values VALUES(4294967299,1,'node 2 size 0.4913016816979662 0.21351261183229836 0.541914063933632 joint hinge dof0 -1.0183941674219104 0.13907035753720504 dof1 -0.13419410827272826 1.0322111986437519 recursion 1');
INSERT INTO mutation_values VALUES(4294967300,1,'neuron 1 type Saw period 1.96405415127959 phase 1.4034008463916854');
INSERT INTO mutation_values VALUES(4294967301,1,'node 3 size 0.772219212717161 0.17903052914752476 0.947885034041081 joint hinge dof0 -0.10435787791101236 0.9134862693036739 dof1 -1.160813222058397 1.1573811537239795 recursion 3');
INSERT INTO mutation_values VALUES(4294967302,1,'node 3 size 0.35042876985721516 0.10168053964330026 0.8302641542786242 joint hinge dof0 -0.16880957989506795 0.5288531051887445 dof1 -0.9833832356486513 1.1064440840585184 recursion 3');
INSERT INTO mutation_values VALUES(4294967303,1,'node 1 size 0.8538912822109372 0.3362649827381523 0.9067600063148854 joint universal dof0 -1.240035421564623 0.38796159679758413 dof1 -1.1351374045604594 1.3478922100045405 recursion 1');
INSERT INTO mutation_values VALUES(4294967304,1,'input 0 kind neuron scope self branch 0 index 2 weight 0.2881448748386727');
CREATE TABLE mutation_rows (
  organism_id INTEGER NOT NULL REFERENCES organism_rows (id),
  ordinal INTEGER NOT NULL,
  site_id INTEGER NOT NULL,      -- in mutation_sites of the organism's run
  old_value TEXT,                -- NULL: the value is mutation_values' row old_value_id
  old_value_id INTEGER REFERENCES mutation_values (id),
  new_value TEXT NOT NULL,
  PRIMARY KEY (organism_id, ordinal),
  CHECK ((old_value IS NULL) <> (old_value_id IS NULL))
) WITHOUT ROWID;
INSERT INTO mutation_rows VALUES(11,0,1,'1',NULL,'3');
INSERT INTO mutation_rows VALUES(11,1,2,'Product',NULL,'Smooth');
INSERT INTO mutation_rows VALUES(12,0,3,'-0.8612882955185654',NULL,'-1');
INSERT INTO mutation_rows VALUES(13,0,4,'2',NULL,'4');
INSERT INTO mutation_rows VALUES(13,1,5,NULL,4294967297,'');
INSERT INTO mutation_rows VALUES(13,2,6,'neuron global 0 1',NULL,'neuron self 0 0');
INSERT INTO mutation_rows VALUES(13,3,7,'neuron global 0 1',NULL,'sensor self 0 1');
INSERT INTO mutation_rows VALUES(13,4,8,'yes',NULL,'no');
INSERT INTO mutation_rows VALUES(13,5,9,NULL,4294967298,'');
INSERT INTO mutation_rows VALUES(13,6,10,NULL,4294967299,'');
INSERT INTO mutation_rows VALUES(14,0,11,'2',NULL,'3');
INSERT INTO mutation_rows VALUES(14,1,12,NULL,4294967300,'');
INSERT INTO mutation_rows VALUES(15,0,13,'neuron global 0 1',NULL,'neuron self 0 2');
INSERT INTO mutation_rows VALUES(15,1,14,'neuron global 0 1',NULL,'sensor self 0 1');
INSERT INTO mutation_rows VALUES(16,0,13,'neuron global 0 1',NULL,'sensor child 1 0');
INSERT INTO mutation_rows VALUES(16,1,14,'neuron global 0 1',NULL,'sensor child 1 0');
INSERT INTO mutation_rows VALUES(17,0,15,'0.772219212717161',NULL,'0.6348305072203407');
INSERT INTO mutation_rows VALUES(18,0,16,'-2.381897031547851',NULL,'-1.976976834027337');
INSERT INTO mutation_rows VALUES(19,0,17,'0',NULL,'5');
INSERT INTO mutation_rows VALUES(19,1,18,NULL,4294967301,'');
INSERT INTO mutation_rows VALUES(19,2,19,'py',NULL,'nz');
INSERT INTO mutation_rows VALUES(19,3,20,NULL,4294967302,'');
INSERT INTO mutation_rows VALUES(20,0,21,'1',NULL,'3');
INSERT INTO mutation_rows VALUES(20,1,22,'neuron child 0 0',NULL,'neuron global 0 0');
INSERT INTO mutation_rows VALUES(21,0,4,'1',NULL,'3');
INSERT INTO mutation_rows VALUES(21,1,5,NULL,4294967297,'');
INSERT INTO mutation_rows VALUES(21,2,23,NULL,4294967303,'');
INSERT INTO mutation_rows VALUES(21,3,24,'hinge',NULL,'universal');
INSERT INTO mutation_rows VALUES(21,4,25,'-2.2247733776420917',NULL,'-2.47949954389187');
INSERT INTO mutation_rows VALUES(22,0,26,'1',NULL,'5');
INSERT INTO mutation_rows VALUES(22,1,27,'-0.9833832356486513',NULL,'-1.0506304556606065');
INSERT INTO mutation_rows VALUES(22,2,28,'yes',NULL,'no');
INSERT INTO mutation_rows VALUES(22,3,29,'1.9479782538717154',NULL,'1.103544611847474');
INSERT INTO mutation_rows VALUES(22,4,30,'sensor self 0 1',NULL,'neuron self 0 0');
INSERT INTO mutation_rows VALUES(22,5,31,'0.21351261183229836',NULL,'0.17427668447705935');
INSERT INTO mutation_rows VALUES(22,6,32,'-3.103887235940708',NULL,'-3.14159');
INSERT INTO mutation_rows VALUES(23,0,33,'0.21351261183229836',NULL,'0.14907786034843043');
INSERT INTO mutation_rows VALUES(23,1,34,'0.2881448748386727',NULL,'0.6655478884793802');
INSERT INTO mutation_rows VALUES(23,2,35,'-0.5443346891207668',NULL,'-0.6816444142069225');
INSERT INTO mutation_rows VALUES(24,0,36,'sensor self 0 1',NULL,'sensor self 0 0');
INSERT INTO mutation_rows VALUES(26,0,17,'0',NULL,'5');
INSERT INTO mutation_rows VALUES(26,1,18,NULL,4294967301,'');
INSERT INTO mutation_rows VALUES(26,2,37,NULL,4294967304,'');
CREATE TABLE evaluation_rows (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES organism_rows (id),
  food_seed INTEGER NOT NULL,
  valid INTEGER NOT NULL,
  invalid_reason TEXT,
  fitness REAL NOT NULL,
  fitness_bits INTEGER NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  trajectory_hash BLOB NOT NULL,
  engine_version INTEGER NOT NULL,
  PRIMARY KEY (run_id, generation, organism_id),
  FOREIGN KEY (run_id, generation) REFERENCES generations (run_id, generation)
) WITHOUT ROWID;
INSERT INTO evaluation_rows VALUES(1,0,1,3745662541957259127,1,NULL,10.587760806723174767,4622149997507739204,0,X'035d4d454ea0ebf0',5);
INSERT INTO evaluation_rows VALUES(1,0,2,3745662541957259127,1,NULL,11.468994569460265964,4622646088013425337,0,X'f7a258bdc0ce02c0',5);
INSERT INTO evaluation_rows VALUES(1,0,3,3745662541957259127,1,NULL,6.3797690321429048054,4618868999786355058,0,X'b30d8740c1a18cb9',5);
INSERT INTO evaluation_rows VALUES(1,0,4,3745662541957259127,1,NULL,31.720340963752075679,4629621699916155079,0,X'18b92b55694e19ba',5);
INSERT INTO evaluation_rows VALUES(1,0,5,3745662541957259127,1,NULL,6.3908441974369036842,4618881469313927838,0,X'fbe63e53282a6aa1',5);
INSERT INTO evaluation_rows VALUES(1,0,6,3745662541957259127,1,NULL,0.10948078216721027211,4592553342419524586,0,X'8879ec0bfafdcf34',5);
INSERT INTO evaluation_rows VALUES(1,0,7,3745662541957259127,1,NULL,0.060457484660007838883,4588873662808164633,0,X'ea9d5f12a3f1e3d5',5);
INSERT INTO evaluation_rows VALUES(1,0,8,3745662541957259127,1,NULL,0.034687078563758591553,4585159755886812490,0,X'b4da91018e6ba8cf',5);
INSERT INTO evaluation_rows VALUES(1,0,9,3745662541957259127,1,NULL,10.442092860295712597,4622067993744082886,0,X'f78a5ae55938b767',5);
INSERT INTO evaluation_rows VALUES(1,0,10,3745662541957259127,1,NULL,7.9952915591630748792,4620687916449029228,0,X'b25103b8d1f8da46',5);
INSERT INTO evaluation_rows VALUES(1,1,4,4604568144557313676,1,NULL,13.854479025810011449,4623988996377014690,0,X'52d6b76771c9bb54',5);
INSERT INTO evaluation_rows VALUES(1,1,10,4604568144557313676,1,NULL,9.8395181515441514363,4621728774339858334,0,X'4d9fdee37575593d',5);
INSERT INTO evaluation_rows VALUES(1,1,11,4604568144557313676,1,NULL,29.858357237772391811,4629097598090249327,0,X'442e5afb258f19d4',5);
INSERT INTO evaluation_rows VALUES(1,1,12,4604568144557313676,1,NULL,6.5593206499160094935,4619071156936079239,0,X'49b6de6f53eea8aa',5);
INSERT INTO evaluation_rows VALUES(1,1,13,4604568144557313676,1,NULL,13.848926626874320077,4623985870654292466,0,X'ff626d3ae17aaf49',5);
INSERT INTO evaluation_rows VALUES(1,1,14,4604568144557313676,1,NULL,68.80198544852339637,4634541926249812392,0,X'363bc81cbc96a0de',5);
INSERT INTO evaluation_rows VALUES(1,1,15,4604568144557313676,1,NULL,13.042180082423316278,4623531712724670969,0,X'f154fc3ab3695cd1',5);
INSERT INTO evaluation_rows VALUES(1,1,16,4604568144557313676,1,NULL,13.042180082423316278,4623531712724670969,0,X'f154fc3ab3695cd1',5);
INSERT INTO evaluation_rows VALUES(1,1,17,4604568144557313676,1,NULL,10.2294290270460273,4621948274649060578,0,X'2e5034e44ac9e730',5);
INSERT INTO evaluation_rows VALUES(1,1,18,4604568144557313676,1,NULL,9.9102409999913501081,4621768587764097507,0,X'e98fae4288649b12',5);
INSERT INTO evaluation_rows VALUES(1,2,14,7763566218257084795,1,NULL,78.093867806002464247,4635195784342354786,0,X'404d3d21852bea3b',5);
INSERT INTO evaluation_rows VALUES(1,2,15,7763566218257084795,1,NULL,13.130785294435671772,4623581593024646210,0,X'5e898423417d4cc2',5);
INSERT INTO evaluation_rows VALUES(1,2,19,7763566218257084795,1,NULL,8.7202672723719292235,4621098692109561569,0,X'aa0a9b8a6111c212',5);
INSERT INTO evaluation_rows VALUES(1,2,20,7763566218257084795,1,NULL,22.320940331992972006,4626976003842236560,0,X'eaf7568c958de165',5);
INSERT INTO evaluation_rows VALUES(1,2,21,7763566218257084795,1,NULL,816.98349762380155425,4650397478661689183,1,X'4d8b1defaa39b7fd',5);
INSERT INTO evaluation_rows VALUES(1,2,22,7763566218257084795,1,NULL,83.940560607540319892,4635607208772391593,0,X'6f349d07fb663cd1',5);
INSERT INTO evaluation_rows VALUES(1,2,23,7763566218257084795,1,NULL,41.554684115631182806,4631045119181332369,0,X'0240b8e89399b777',5);
INSERT INTO evaluation_rows VALUES(1,2,24,7763566218257084795,1,NULL,13.130785294435671772,4623581593024646210,0,X'5e898423417d4cc2',5);
INSERT INTO evaluation_rows VALUES(1,2,25,7763566218257084795,1,NULL,78.093867806002464247,4635195784342354786,0,X'404d3d21852bea3b',5);
INSERT INTO evaluation_rows VALUES(1,2,26,7763566218257084795,1,NULL,28.77721776559296174,4628793284382496651,0,X'c57bd27b700ba058',5);
CREATE TABLE simulation_rows (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  organism_id INTEGER NOT NULL,
  sim INTEGER NOT NULL,
  direction REAL,
  foods TEXT NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  steps INTEGER NOT NULL,
  w_l REAL NOT NULL,
  w_s TEXT NOT NULL,
  w_r REAL NOT NULL,
  w REAL NOT NULL,
  log_w REAL NOT NULL,
  outcome INTEGER NOT NULL CHECK (outcome BETWEEN 0 AND 2),  -- completed diverged implausible
  diverged_at_step INTEGER NOT NULL,
  trajectory_hash BLOB NOT NULL,
  checkpoints BLOB NOT NULL,  -- 8 bytes per checkpoint
  end_reason TEXT NOT NULL,
  PRIMARY KEY (run_id, generation, organism_id, sim),
  FOREIGN KEY (run_id, generation, organism_id)
    REFERENCES evaluation_rows (run_id, generation, organism_id)
) WITHOUT ROWID;
INSERT INTO simulation_rows VALUES(1,0,1,0,0.0,'[[3.8984482119979225, 0.15828457066724036]]',0,500,10.596768557491682116,'[0.9737575879569048]',0.0,10.318683790680672984,2.333956212256816709,0,0,X'bfc938367c83edde',X'585588e5ec8c24b054f6e7d2a9914ae76b12358a1d1440b5938ca624eb7af20c551f33d45f2d70332eea20939869fc827c341fbed6462f9ecc3faab902c6f592724148d6ec48e3d80462391f8c201704520e9f847656d03dbfc938367c83edde','');
INSERT INTO simulation_rows VALUES(1,0,1,1,3.1415926535897931159,'[[-3.9264613329478366, -0.11431332870058997]]',0,500,10.596768557491682116,'[1.0252044667285893]',0.0,10.863854458029544858,2.3854411740062007041,0,0,X'bfc938367c83edde',X'585588e5ec8c24b054f6e7d2a9914ae76b12358a1d1440b5938ca624eb7af20c551f33d45f2d70332eea20939869fc827c341fbed6462f9ecc3faab902c6f592724148d6ec48e3d80462391f8c201704520e9f847656d03dbfc938367c83edde','');
INSERT INTO simulation_rows VALUES(1,0,2,0,0.0,'[[3.8280233814063687, -0.41108890026239175]]',0,500,11.482585767956505762,'[1.000864611001977]',0.0,11.492513737942626761,2.4416958440808360641,0,0,X'5e3b43ead388e17d',X'7e39f3ec65bebc5b906ab578b854fff0a4a92f59be6e9d24dcb705389b5f69aee21e0ccf2691d44e7fc0a5fc9e5284a4d9289b852218781d2160f02b36656c8a657ba30114c95724661645dd10666de8b89b275772c4ca2b5e3b43ead388e17d','');
INSERT INTO simulation_rows VALUES(1,0,2,1,3.1415926535897931159,'[[-3.9968861635393904, -0.6836867996302222]]',0,500,11.482585767956505762,'[0.9967723092791854]',0.0,11.445523532422313906,2.4375986956892501389,0,0,X'5e3b43ead388e17d',X'7e39f3ec65bebc5b906ab578b854fff0a4a92f59be6e9d24dcb705389b5f69aee21e0ccf2691d44e7fc0a5fc9e5284a4d9289b852218781d2160f02b36656c8a657ba30114c95724661645dd10666de8b89b275772c4ca2b5e3b43ead388e17d','');
INSERT INTO simulation_rows VALUES(1,0,3,0,0.0,'[[3.8590788629945907, 0.15747572560375145]]',0,500,6.703449786317997372,'[1.0340569734631762]',0.0,6.9317489978023640873,1.9361121619944385852,0,0,X'1636267f2933ce71',X'5799b16ee926eccfbd49de450958e3c9005a720820d6dd3007780473b4a00049b0398d8896e8352f4161a3c912d04e2012d18266ee043d28f1f76123b8990fe281035e7145515fe27b78d650f1420af8f7bb4619994a01031636267f2933ce71','');
INSERT INTO simulation_rows VALUES(1,0,3,1,3.1415926535897931159,'[[-3.9658306819511684, -0.11512217376407888]]',0,500,6.052272060034106893,'[0.9701717891351522]',0.0,5.8717436128159823383,1.7701516276913944469,0,0,X'37c47cbdbfc02e24',X'5799b16ee926eccfbd49de450958e3c96e564612a91e0ca426630bbfef2a41f98cdf18aa4002f6315a38280ca2ebe9ff4b69e7824cb98b8af13a705f28e290542a64e6e7864634f2d66a0af0a2cfa3f0e04b0c44010362b937c47cbdbfc02e24','');
INSERT INTO simulation_rows VALUES(1,0,4,0,0.0,'[[3.8435908749109724, 0.14784430852524832]]',0,500,31.899287420152909078,'[1.0144622404586625]',0.0,32.360622585283159934,3.4769423313526570673,0,0,X'6c1a943cb2bdde44',X'f7064b4b4d8b4415608a4dd328a840cda96386ac3858cc4b521e3f17d651f478322e85ef65db395335b0b36e45eb791d27d39b7dfec1e0eac9328388c9acfbd0594f0cdeb296a78a7c7518116800ced208929b88e27f015b6c1a943cb2bdde44','');
INSERT INTO simulation_rows VALUES(1,0,4,1,3.1415926535897931159,'[[-3.981318670034787, -0.12475359084258202]]',0,500,31.899287420152909078,'[0.9747154358944707]',0.0,31.092727842457357212,3.436973960410117268,0,0,X'6c1a943cb2bdde44',X'f7064b4b4d8b4415608a4dd328a840cda96386ac3858cc4b521e3f17d651f478322e85ef65db395335b0b36e45eb791d27d39b7dfec1e0eac9328388c9acfbd0594f0cdeb296a78a7c7518116800ced208929b88e27f015b6c1a943cb2bdde44','');
INSERT INTO simulation_rows VALUES(1,0,5,0,0.0,'[[3.836816346192155, 0.3920887895445556]]',0,500,6.3929916008304559227,'[0.9768195951831699]',0.0,6.2447994675326112812,1.8317490321784866136,0,0,X'b35dd4b24314f9e6',X'827a67885ea17951b929308e856ff5d1f9eb3a6539ec2ee5ad79522ce3dc910928b53c5334cc0a1193456672d191869331b5f9c8fb169b9d2086f5d8a7998aa07b106f5b3d7785853143470e32f529cf3952b166428db04cb35dd4b24314f9e6','');
INSERT INTO simulation_rows VALUES(1,0,5,1,3.1415926535897931159,'[[-3.9880931987536035, 0.11949089017672533]]',0,500,6.3929916008304559227,'[1.023042861275345]',0.0,6.5403044194228385777,1.8779837116981754618,0,0,X'b35dd4b24314f9e6',X'827a67885ea17951b929308e856ff5d1f9eb3a6539ec2ee5ad79522ce3dc910928b53c5334cc0a1193456672d191869331b5f9c8fb169b9d2086f5d8a7998aa07b106f5b3d7785853143470e32f529cf3952b166428db04cb35dd4b24314f9e6','');
INSERT INTO simulation_rows VALUES(1,0,6,0,0.0,'[[3.949440586588608, 0.15934961782700283]]',0,500,0.10948048954527175857,'[0.9997614811924641]',0.0,0.10945437638945697267,-2.2122474705275299022,0,0,X'58906df253d6dff1',X'3f48ee82795e0ffa1b2124ebccd98fa3344403de8cf499f4902a83a5695307ed05ebc473045afb5c4ebba6855c081cf0b3378bcebf8b909d10261788c879b9998a5d55f63697577eef5446629d19835b12fe2463fe23688f58906df253d6dff1','');
INSERT INTO simulation_rows VALUES(1,0,6,1,3.1415926535897931159,'[[-3.875468958357151, -0.1132482815408275]]',0,500,0.10948048954527175857,'[1.0002439226402327]',0.0,0.10950719431533562087,-2.2117650303739169181,0,0,X'58906df253d6dff1',X'3f48ee82795e0ffa1b2124ebccd98fa3344403de8cf499f4902a83a5695307ed05ebc473045afb5c4ebba6855c081cf0b3378bcebf8b909d10261788c879b9998a5d55f63697577eef5446629d19835b12fe2463fe23688f58906df253d6dff1','');
INSERT INTO simulation_rows VALUES(1,0,7,0,0.0,'[[3.9307865069399988, 0.1589049825223953]]',0,500,0.060457523429645408652,'[1.0002890166777596]',0.0,0.060474996662212621156,-2.805525277678893925,0,0,X'9b10dcba8d30a2d1',X'5263fcf576a1bdb39ac6703d564d3df988a6e475cc69f4d7d3d5cf41274bd373ed115b47b9b45a000a682e41b29ca281109d3b5b06c1ffc84386446c8de15e3b76626ce42f65c8fb2f435535d1d328a03e54d6a46d2faf109b10dcba8d30a2d1','');
INSERT INTO simulation_rows VALUES(1,0,7,1,3.1415926535897931159,'[[-3.8941230380057603, -0.11369291684543503]]',0,500,0.060457523429645408652,'[0.9997097846583523]',0.0,0.060439977728828087055,-2.806104510061648849,0,0,X'9b10dcba8d30a2d1',X'5263fcf576a1bdb39ac6703d564d3df988a6e475cc69f4d7d3d5cf41274bd373ed115b47b9b45a000a682e41b29ca281109d3b5b06c1ffc84386446c8de15e3b76626ce42f65c8fb2f435535d1d328a03e54d6a46d2faf109b10dcba8d30a2d1','');
INSERT INTO simulation_rows VALUES(1,0,8,0,0.0,'[[3.5948978815186146, 0.16045895406316185]]',0,500,0.034687045205631303335,'[1.0000098199649683]',0.0,0.034687385831200075181,-3.3613791788336908616,0,0,X'561b1b3a74ad04d0',X'd7ecfc4f6e4ab36754aa9b5a85df3e88032b7b75a57a38ffd8787600ac7ff304f05ea2730dd4fb1d2286f59a3c0fa0ecead4988973e458615f3f85581fb9f7734ba231d576ec4d541936a70680bca8290edbee435f9b8893561b1b3a74ad04d0','');
INSERT INTO simulation_rows VALUES(1,0,8,1,3.1415926535897931159,'[[-4.2300116634271445, -0.11213894530466847]]',0,500,0.034687045205631303335,'[0.9999921034902008]',0.0,0.034686771299038937632,-3.3613968952914201615,0,0,X'561b1b3a74ad04d0',X'd7ecfc4f6e4ab36754aa9b5a85df3e88032b7b75a57a38ffd8787600ac7ff304f05ea2730dd4fb1d2286f59a3c0fa0ecead4988973e458615f3f85581fb9f7734ba231d576ec4d541936a70680bca8290edbee435f9b8893561b1b3a74ad04d0','');
INSERT INTO simulation_rows VALUES(1,0,9,0,0.0,'[[3.9291091628849317, 0.042429800870810344]]',0,500,10.493069754127635206,'[0.9756101741709746]',0.0,10.23714561041264659,2.3260228317705027301,0,0,X'8e546473bd59d129',X'5c29f6e921a264c87b55499d37c295ef7e45fe20fc316110b0574da63395b95abb89ec533fe49a6dccc11103c57f5db5ba9de32970634b01e8b0747b782f0d9f3600c5e9fdbf4627bed31e63b1a0991caf70718c0bc76de28e546473bd59d129','');
INSERT INTO simulation_rows VALUES(1,0,9,1,3.1415926535897931159,'[[-3.8958003820608273, -0.23016809849701997]]',0,500,10.493069754127635206,'[1.0150645517074528]',0.0,10.651143146008600126,2.3656672240485501212,0,0,X'8e546473bd59d129',X'5c29f6e921a264c87b55499d37c295ef7e45fe20fc316110b0574da63395b95abb89ec533fe49a6dccc11103c57f5db5ba9de32970634b01e8b0747b782f0d9f3600c5e9fdbf4627bed31e63b1a0991caf70718c0bc76de28e546473bd59d129','');
INSERT INTO simulation_rows VALUES(1,0,10,0,0.0,'[[4.206309875269618, 0.9390047104336785]]',0,500,8.0001957614163003995,'[0.9881374079529587]',0.0,7.9052927028021482414,2.0675324975283864148,0,0,X'03a208cc7017f638',X'531b6c5d0e3e88fbd4d7117f9604e5b28825939bb4c9113ce218d5509f9ce86bddb51b58ca1f6fdcb0c25b9fc29e6068996c75743746c228615d1ccc1515fb99db8413edf4bafe6511ebe8dd80acadb23d23dae089ae499303a208cc7017f638','');
INSERT INTO simulation_rows VALUES(1,0,10,1,3.1415926535897931159,'[[-3.6185996696761413, 0.6664068110658481]]',0,500,8.0001957614163003995,'[1.0107646438447422]',0.0,8.086315019476161936,2.0901731290889671299,0,0,X'03a208cc7017f638',X'531b6c5d0e3e88fbd4d7117f9604e5b28825939bb4c9113ce218d5509f9ce86bddb51b58ca1f6fdcb0c25b9fc29e6068996c75743746c228615d1ccc1515fb99db8413edf4bafe6511ebe8dd80acadb23d23dae089ae499303a208cc7017f638','');
INSERT INTO simulation_rows VALUES(1,1,4,0,0.0,'[[4.042065591177802, -0.0823059840570365]]',0,500,13.879544699814255537,'[0.970473351481764]',0.0,13.4697282618696903,2.6004448166382108098,0,0,X'dfb0b1a4adf5b29a',X'6e30ea086d699d69117d0866b570e3ff3b4278dd542d28c6fd41526551610ec98a743061378bec176285f2e50f33f597a9b422753b914ca9f132047060d4ea9a022358ff6b7558a8d1beca268d643ea438c7b37a97dcb626dfb0b1a4adf5b29a','');
INSERT INTO simulation_rows VALUES(1,1,4,1,3.1415926535897931159,'[[-4.221064339871128, 0.1577446908472812]]',0,500,13.879544699814255537,'[1.0267065786431857]',0.0,14.250219851871458232,2.6567723347971519132,0,0,X'dfb0b1a4adf5b29a',X'6e30ea086d699d69117d0866b570e3ff3b4278dd542d28c6fd41526551610ec98a743061378bec176285f2e50f33f597a9b422753b914ca9f132047060d4ea9a022358ff6b7558a8d1beca268d643ea438c7b37a97dcb626dfb0b1a4adf5b29a','');
INSERT INTO simulation_rows VALUES(1,1,10,0,0.0,'[[4.434246744077837, 0.6905463593066307]]',0,500,9.8474285961706513603,'[0.9649789512556814]',0.0,9.5025613192979623278,2.2515613748252412129,0,0,X'13526382325135ba',X'c42cedf57365a982f1bbe344e1643426236583aa4f6e7f6248b8ca4edb097e0f85966d135c6c86de4e68d26f304c7920f33a9a26fc63f955e492cea83fa9b995488a4fbc0524be1a47fe31ee92dc9185565a3777f923113b13526382325135ba','');
INSERT INTO simulation_rows VALUES(1,1,10,1,3.1415926535897931159,'[[-3.828883186971094, 0.9305970342109484]]',0,500,9.8474285961706513603,'[1.0346277946574063]',0.0,10.18842333150232271,2.3212521082270884953,0,0,X'13526382325135ba',X'c42cedf57365a982f1bbe344e1643426236583aa4f6e7f6248b8ca4edb097e0f85966d135c6c86de4e68d26f304c7920f33a9a26fc63f955e492cea83fa9b995488a4fbc0524be1a47fe31ee92dc9185565a3777f923113b13526382325135ba','');
INSERT INTO simulation_rows VALUES(1,1,11,0,0.0,'[[4.023863678611541, -0.06573940902372431]]',0,500,29.968882255419128312,'[1.0158589246145255]',0.0,30.444156499889423628,3.4158940709742942054,0,0,X'5b963435b1239860',X'd584b72ac2b8afbd469fae92f040133d7e8c24fe7b73600847559fbc8e3262e222c4ba1c43718abb794bf35fd5b58fc79147c9427a38a0a30d7a2e884b97f5862d0ec54c81593a00706537b62b4742f9e8dcacf916a272a95b963435b1239860','');
INSERT INTO simulation_rows VALUES(1,1,11,1,3.1415926535897931159,'[[-4.23926625243739, 0.1743112658805934]]',0,500,29.968882255419128312,'[0.9771412072358457]',0.0,29.283829786569160803,3.377035479261328188,0,0,X'5b963435b1239860',X'd584b72ac2b8afbd469fae92f040133d7e8c24fe7b73600847559fbc8e3262e222c4ba1c43718abb794bf35fd5b58fc79147c9427a38a0a30d7a2e884b97f5862d0ec54c81593a00706537b62b4742f9e8dcacf916a272a95b963435b1239860','');
INSERT INTO simulation_rows VALUES(1,1,12,0,0.0,'[[4.41463408811798, 0.7181758235305605]]',0,500,6.5633972770596020751,'[0.9875483181741481]',0.0,6.4816719424689939188,1.8689784928969441768,0,0,X'dd6de932caea36b1',X'feea8749221e3e0e8ce5332c6acad198c6bfb8aedd5da41f4ed7c50f9558583d9f4da1dd40e692cdb9a98c035df3c724ea47058ef295a808458338d1a646068a68ba87340c87ccd805b5b02927697df2709b2fd72e9ab2eedd6de932caea36b1','');
INSERT INTO simulation_rows VALUES(1,1,12,1,3.1415926535897931159,'[[-3.8484958429309506, 0.9582264984348783]]',0,500,6.5633972770596020751,'[1.0113511780621385]',0.0,6.6378995682440606884,1.8927955833617020608,0,0,X'dd6de932caea36b1',X'feea8749221e3e0e8ce5332c6acad198c6bfb8aedd5da41f4ed7c50f9558583d9f4da1dd40e692cdb9a98c035df3c724ea47058ef295a808458338d1a646068a68ba87340c87ccd805b5b02927697df2709b2fd72e9ab2eedd6de932caea36b1','');
INSERT INTO simulation_rows VALUES(1,1,13,0,0.0,'[[4.694765708406966, 0.5865390502857205]]',0,500,13.852994948893563531,'[1.068730834212405]',0.0,14.80512284807125134,2.6949732592611921333,0,0,X'e8bb6391d9aad03c',X'9aab68b7e0dfe5644f8034b7b9955492424ed6ba8c55bf8d0d33e3adfb918ae0e6026893a421bd3d1698d50d66cfd472e25249cb05b0389d7c0ae0368259608a129771fdf0ac45c9479e37a248214a1bdc46c99921c3449de8bb6391d9aad03c','');
INSERT INTO simulation_rows VALUES(1,1,13,1,3.1415926535897931159,'[[-3.5683642226419643, 0.8265897251900383]]',0,500,13.852994948893563531,'[0.935139791929254]',0.0,12.954486814105333536,2.5614422002696239921,0,0,X'e8bb6391d9aad03c',X'9aab68b7e0dfe5644f8034b7b9955492424ed6ba8c55bf8d0d33e3adfb918ae0e6026893a421bd3d1698d50d66cfd472e25249cb05b0389d7c0ae0368259608a129771fdf0ac45c9479e37a248214a1bdc46c99921c3449de8bb6391d9aad03c','');
INSERT INTO simulation_rows VALUES(1,1,14,0,0.0,'[[4.0706275000203656, 0.5360182345797411]]',0,500,100.0,'[1.1637623813580888]',0.0,116.37623813580893284,4.7568283747312598563,0,0,X'3825fde47e3b1a78',X'cd52a050d24d714f0d77e690b398a476840552b777515bf3724af9ddacd0380fb3d8ad4ead3e5bfafbc7d0714e05392e0c5a0c79bf0adf1068635e5e005fe15c977500739401e42e94a3b026a5c07b889ffbb9c7a27472f13825fde47e3b1a78','');
INSERT INTO simulation_rows VALUES(1,1,14,1,3.1415926535897931159,'[[-4.192502431028565, 0.7760689094840587]]',0,500,100.0,'[0.40675942765349316]',0.0,40.675942765349333285,3.7056368308413962786,0,0,X'3825fde47e3b1a78',X'cd52a050d24d714f0d77e690b398a476840552b777515bf3724af9ddacd0380fb3d8ad4ead3e5bfafbc7d0714e05392e0c5a0c79bf0adf1068635e5e005fe15c977500739401e42e94a3b026a5c07b889ffbb9c7a27472f13825fde47e3b1a78','');
INSERT INTO simulation_rows VALUES(1,1,15,0,0.0,'[[4.113733574556505, -0.07133257945017336]]',0,500,13.06532434486146954,'[0.9858543515686051]',0.0,12.880506860036911476,2.555715072389256548,0,0,X'9ea73c64abf70986',X'a726d76452a5be48eaebaf420395c3ae77276f308ed80a35ea7643cadcda24797c03e75b145c69c28a393d41b486b98a06c42ff57b22e2b5616919816e442fbe687ede04057b8ad726892791475163a4e667ff3a0fc4821e9ea73c64abf70986','');
INSERT INTO simulation_rows VALUES(1,1,15,1,3.1415926535897931159,'[[-4.149396356492425, 0.16871809545414435]]',0,500,13.06532434486146954,'[1.010758113777274]',0.0,13.205882590700479539,2.5806623811301379056,0,0,X'9ea73c64abf70986',X'a726d76452a5be48eaebaf420395c3ae77276f308ed80a35ea7643cadcda24797c03e75b145c69c28a393d41b486b98a06c42ff57b22e2b5616919816e442fbe687ede04057b8ad726892791475163a4e667ff3a0fc4821e9ea73c64abf70986','');
INSERT INTO simulation_rows VALUES(1,1,16,0,0.0,'[[4.113733574556505, -0.07133257945017336]]',0,500,13.06532434486146954,'[0.9858543515686051]',0.0,12.880506860036911476,2.555715072389256548,0,0,X'9ea73c64abf70986',X'a726d76452a5be48eaebaf420395c3ae77276f308ed80a35ea7643cadcda24797c03e75b145c69c28a393d41b486b98a06c42ff57b22e2b5616919816e442fbe687ede04057b8ad726892791475163a4e667ff3a0fc4821e9ea73c64abf70986','');
INSERT INTO simulation_rows VALUES(1,1,16,1,3.1415926535897931159,'[[-4.149396356492425, 0.16871809545414435]]',0,500,13.06532434486146954,'[1.010758113777274]',0.0,13.205882590700479539,2.5806623811301379056,0,0,X'9ea73c64abf70986',X'a726d76452a5be48eaebaf420395c3ae77276f308ed80a35ea7643cadcda24797c03e75b145c69c28a393d41b486b98a06c42ff57b22e2b5616919816e442fbe687ede04057b8ad726892791475163a4e667ff3a0fc4821e9ea73c64abf70986','');
INSERT INTO simulation_rows VALUES(1,1,17,0,0.0,'[[4.4568022192375185, 0.6314555102776747]]',0,500,10.235977206855245924,'[0.958359295174537]',0.0,9.8097439013844205391,2.2833761673633596878,0,0,X'5d81b4de9751cf2e',X'f6877c10299471cf93a75e328f6597c42cf50cd3b49c9b70ad7c49cd7dcae5ccc2d713330a24a5fafcc47ec35be6a355d668f60bf3ae05253e2010dabc0585e336c08714304de024f2092570a63a5dc328424b232998bf965d81b4de9751cf2e','');
INSERT INTO simulation_rows VALUES(1,1,17,1,3.1415926535897931159,'[[-3.806327711811412, 0.8715061851819923]]',0,500,10.235977206855245924,'[1.0421153843586852]',0.0,10.667069321208696664,2.3671613622824616562,0,0,X'5d81b4de9751cf2e',X'f6877c10299471cf93a75e328f6597c42cf50cd3b49c9b70ad7c49cd7dcae5ccc2d713330a24a5fafcc47ec35be6a355d668f60bf3ae05253e2010dabc0585e336c08714304de024f2092570a63a5dc328424b232998bf965d81b4de9751cf2e','');
INSERT INTO simulation_rows VALUES(1,1,18,0,0.0,'[[4.328404840117605, 0.6520121601800483]]',0,500,9.9204593539809717839,'[0.9773535080441216]',0.0,9.6957957510224215269,2.2716923638227415338,0,0,X'2e8fb472d7670a09',X'eefe9dbcd31b03a75c4ec1468fc9d4c66a91ba7e1a1aa4b15153fad6495bcfc5024c560ab6ef59f752cb1bd5caf49f74bb2306690d86317cb8044cdc4bf5c94d14a1d499d48a3d46483db4e872f379f0cafb526e0ba5b7ff2e8fb472d7670a09','');
INSERT INTO simulation_rows VALUES(1,1,18,1,3.1415926535897931159,'[[-3.934725090931326, 0.892062835084366]]',0,500,9.9204593539809717839,'[1.0210645340947562]',0.0,10.129429208278548201,2.3154449700075652174,0,0,X'2e8fb472d7670a09',X'eefe9dbcd31b03a75c4ec1468fc9d4c66a91ba7e1a1aa4b15153fad6495bcfc5024c560ab6ef59f752cb1bd5caf49f74bb2306690d86317cb8044cdc4bf5c94d14a1d499d48a3d46483db4e872f379f0cafb526e0ba5b7ff2e8fb472d7670a09','');
INSERT INTO simulation_rows VALUES(1,2,14,0,0.0,'[[3.7995644497822, 0.31423571409350737]]',0,500,100.0,'[1.279216937683048]',0.0,127.92169376830480587,4.8514183092784461948,0,0,X'8dc6988ab82e089f',X'07123d53c03d2cc844900f2f8d94e060e5398b40bfef975ea43af0fff7372083956b1bcb407f1def741037f6b6f1828d0a05f65c1032c920b3e035dd5ccd3210f920ad9da2e54b7e62b118b3c58435df179a0f5a289772708dc6988ab82e089f','');
INSERT INTO simulation_rows VALUES(1,2,14,1,3.1415926535897931159,'[[-4.180623326032942, 0.4370945793119414]]',0,500,100.0,'[0.4767488616862305]',0.0,47.674886168623075376,3.8644047638302096991,0,0,X'8dc6988ab82e089f',X'07123d53c03d2cc844900f2f8d94e060e5398b40bfef975ea43af0fff7372083956b1bcb407f1def741037f6b6f1828d0a05f65c1032c920b3e035dd5ccd3210f920ad9da2e54b7e62b118b3c58435df179a0f5a289772708dc6988ab82e089f','');
INSERT INTO simulation_rows VALUES(1,2,15,0,0.0,'[[3.924618315564724, -0.17745609546666313]]',0,500,13.119994207751590308,'[0.9870285886721312]',0.0,12.949809366263588472,2.561081067285349011,0,0,X'a9b478e9464603e9',X'5665a9289fbc38cf11f2fb42d275e0bb39ebb74d45f46c48cfc22f23482cbccd4ef7d730668af9dedecbc023637477bf947fd69d4051b3b5ca8fed10bc251c87640409a793c33e55bfa24930d203c46c38942f6e0394ec7ea9b478e9464603e9','');
INSERT INTO simulation_rows VALUES(1,2,15,1,3.1415926535897931159,'[[-4.055569460250418, -0.05459723024822915]]',0,500,13.119994207751590308,'[1.014809167070466]',0.0,13.314290393937731948,2.5888379241121803886,0,0,X'a9b478e9464603e9',X'5665a9289fbc38cf11f2fb42d275e0bb39ebb74d45f46c48cfc22f23482cbccd4ef7d730668af9dedecbc023637477bf947fd69d4051b3b5ca8fed10bc251c87640409a793c33e55bfa24930d203c46c38942f6e0394ec7ea9b478e9464603e9','');
INSERT INTO simulation_rows VALUES(1,2,19,0,0.0,'[[3.9196077151541124, -0.25674757990627783]]',0,500,8.7158028107066058964,'[0.9639994485742059]',0.0,8.4020291034026843846,2.1284732366072569575,0,0,X'f2e120ad72cacb02',X'518c8cc7222750628f61cd670c49dc8ae458ec06b0fc1816c9657a8d662f197608d619a60d10609bb143ed3bb11afd17dd7487f79298cc80f01010a753c433f1ada847adb5186ba325e3fa840f890cae8d30fdbd0093425af2e120ad72cacb02','');
INSERT INTO simulation_rows VALUES(1,2,19,1,3.1415926535897931159,'[[-4.06058006066103, -0.13388871468784386]]',0,500,8.7158028107066058964,'[1.0384079742496546]',0.0,9.050559140625296095,2.2028265392978210179,0,0,X'f2e120ad72cacb02',X'518c8cc7222750628f61cd670c49dc8ae458ec06b0fc1816c9657a8d662f197608d619a60d10609bb143ed3bb11afd17dd7487f79298cc80f01010a753c433f1ada847adb5186ba325e3fa840f890cae8d30fdbd0093425af2e120ad72cacb02','');
INSERT INTO simulation_rows VALUES(1,2,20,0,0.0,'[[4.6819552574764876, -0.3562650571398617]]',0,500,22.406838303360071761,'[1.086385266042191]',0.0,24.342458991360182095,3.192222109217416559,0,0,X'42e59d240dce0648',X'd12aeb1455f01e9af481a45dc61cdfbe1d454f2f558283d676556389f05c8086f69b371752b6e410fa4205da001748692a1357689470d7c2a22f85dcdb8ab9f8e1730cb2941c0212322c91fc17e1875e6b7ef82357c97ba742e59d240dce0648','');
INSERT INTO simulation_rows VALUES(1,2,20,1,3.1415926535897931159,'[[-3.2982325183386534, -0.23340619192142767]]',0,500,22.406838303360071761,'[0.9134398321711115]',0.0,20.467298619306454553,3.0188284231731077333,0,0,X'42e59d240dce0648',X'd12aeb1455f01e9af481a45dc61cdfbe1d454f2f558283d676556389f05c8086f69b371752b6e410fa4205da001748692a1357689470d7c2a22f85dcdb8ab9f8e1730cb2941c0212322c91fc17e1875e6b7ef82357c97ba742e59d240dce0648','');
INSERT INTO simulation_rows VALUES(1,2,21,0,0.0,'[[4.330221245080125, -0.3323971074147083]]',0,500,100.0,'[0.3155018561762623]',0.0,31.550185617626240741,3.4515794722544241857,0,0,X'b4ebcd54d7a392fb',X'4583ade7412b057e0e67aae55991277a0f68120fae72bf3da31a3507edbb42bf3a98980650726a04552611f8ecd5ac174f0e9ca3b56f39b5b2ae2714feafd4ebbebdce59d4d75780ebfc0b2e10a6bd2594741f2ad529a77fb4ebcd54d7a392fb','');
INSERT INTO simulation_rows VALUES(1,2,21,1,3.1415926535897931159,'[[-3.6499665307350164, -0.20953824219627432], [-5.70006208356137, -0.4785712682389902]]',1,871,100.0,'[2.770506875316941, 1.2592120622612]',20806.700471821357495,21155.566039419012667,9.959658319563832407,0,0,X'cb212da474a6c23b',X'4583ade7412b057e0e67aae55991277a0f68120fae72bf3da31a3507edbb42bf3a98980650726a04552611f8ecd5ac174f0e9ca3b56f39b5b2ae2714feafd4ebbebdce59d4d75780ebfc0b2e10a6bd2594741f2ad529a77fb4ebcd54d7a392fb85e2795763c2fe4232757c8e8bf37dcb7834ff4a7fea7d4f2c517559e9e53960340d189ce609ac1e06ea8ccb327149692a0361d2b811caff','');
INSERT INTO simulation_rows VALUES(1,2,22,0,0.0,'[[3.9221993674888425, 0.2081152734749388]]',0,500,85.203027437751657656,'[0.7309010805303021]',0.0,62.274984818705632961,4.1315598173699026318,0,0,X'5397a007a10ef535',X'a8d95a0ae82f09998e77a260dd4533cd9e721499fc21168577d677dcbefdd739c438b5b6c9a324d167276a95d73c494ec4b65881b2669bf5a51241816538f9271e29366856675835b66bf38d4df338e926f1bcc02034188e5397a007a10ef535','');
INSERT INTO simulation_rows VALUES(1,2,22,1,3.1415926535897931159,'[[-4.0579884083263, 0.3309741386933728]]',0,500,85.203027437751657656,'[1.3279296685532214]',0.0,113.14362798514456188,4.7286580557359192411,0,0,X'5397a007a10ef535',X'a8d95a0ae82f09998e77a260dd4533cd9e721499fc21168577d677dcbefdd739c438b5b6c9a324d167276a95d73c494ec4b65881b2669bf5a51241816538f9271e29366856675835b66bf38d4df338e926f1bcc02034188e5397a007a10ef535','');
INSERT INTO simulation_rows VALUES(1,2,23,0,0.0,'[[3.924497801555272, -0.17696697843349948]]',0,500,42.211953935784265468,'[0.9147174225372556]',0.0,38.612009704401948795,3.6535633603175798889,0,0,X'a8fb754760cf0004',X'f78a8d21b7a0249c1698229588173fe6e3493183c4fd79689c1ac8b43d99bc7170aef8da7063a799ce3230956ca1f29c43c128200a83d623a16b3a6bc495594d63f7d45ec2975a4eaa6149e0ad4ae31b9bb9a49195cc73a5a8fb754760cf0004','');
INSERT INTO simulation_rows VALUES(1,2,23,1,3.1415926535897931159,'[[-4.055689974259869, -0.054108113215065486]]',0,500,42.211953935784265468,'[1.05945400827772]',0.0,44.721623794501127236,3.8004571384403509348,0,0,X'a8fb754760cf0004',X'f78a8d21b7a0249c1698229588173fe6e3493183c4fd79689c1ac8b43d99bc7170aef8da7063a799ce3230956ca1f29c43c128200a83d623a16b3a6bc495594d63f7d45ec2975a4eaa6149e0ad4ae31b9bb9a49195cc73a5a8fb754760cf0004','');
INSERT INTO simulation_rows VALUES(1,2,24,0,0.0,'[[3.924618315564724, -0.17745609546666313]]',0,500,13.119994207751590308,'[0.9870285886721312]',0.0,12.949809366263588472,2.561081067285349011,0,0,X'a9b478e9464603e9',X'5665a9289fbc38cf11f2fb42d275e0bb39ebb74d45f46c48cfc22f23482cbccd4ef7d730668af9dedecbc023637477bf947fd69d4051b3b5ca8fed10bc251c87640409a793c33e55bfa24930d203c46c38942f6e0394ec7ea9b478e9464603e9','');
INSERT INTO simulation_rows VALUES(1,2,24,1,3.1415926535897931159,'[[-4.055569460250418, -0.05459723024822915]]',0,500,13.119994207751590308,'[1.014809167070466]',0.0,13.314290393937731948,2.5888379241121803886,0,0,X'a9b478e9464603e9',X'5665a9289fbc38cf11f2fb42d275e0bb39ebb74d45f46c48cfc22f23482cbccd4ef7d730668af9dedecbc023637477bf947fd69d4051b3b5ca8fed10bc251c87640409a793c33e55bfa24930d203c46c38942f6e0394ec7ea9b478e9464603e9','');
INSERT INTO simulation_rows VALUES(1,2,25,0,0.0,'[[3.7995644497822, 0.31423571409350737]]',0,500,100.0,'[1.279216937683048]',0.0,127.92169376830480587,4.8514183092784461948,0,0,X'8dc6988ab82e089f',X'07123d53c03d2cc844900f2f8d94e060e5398b40bfef975ea43af0fff7372083956b1bcb407f1def741037f6b6f1828d0a05f65c1032c920b3e035dd5ccd3210f920ad9da2e54b7e62b118b3c58435df179a0f5a289772708dc6988ab82e089f','');
INSERT INTO simulation_rows VALUES(1,2,25,1,3.1415926535897931159,'[[-4.180623326032942, 0.4370945793119414]]',0,500,100.0,'[0.4767488616862305]',0.0,47.674886168623075376,3.8644047638302096991,0,0,X'8dc6988ab82e089f',X'07123d53c03d2cc844900f2f8d94e060e5398b40bfef975ea43af0fff7372083956b1bcb407f1def741037f6b6f1828d0a05f65c1032c920b3e035dd5ccd3210f920ad9da2e54b7e62b118b3c58435df179a0f5a289772708dc6988ab82e089f','');
INSERT INTO simulation_rows VALUES(1,2,26,0,0.0,'[[3.2344106380219433, 0.1361078916910773]]',0,500,29.05328603080634764,'[1.0131241919101617]',0.0,29.434586932295466964,3.3821704091660445001,0,0,X'8862dd92ca13f4f0',X'aa3cea1d377a3e281bebd3af5b2be43e44f528e1fac492ff455e3bb4cf293a1f7aa671575a175f6c1c394b2c9c519bafacbec4179fdf42687dab3e8dd22ab953ee550b6c6fcd2b1b0f61d99d5d6ad9b5e5287e708efd54b38862dd92ca13f4f0','');
INSERT INTO simulation_rows VALUES(1,2,26,1,3.1415926535897931159,'[[-4.7457771377931985, 0.2589667569095113]]',0,500,29.05328603080634764,'[0.9683768555696184]',0.0,28.134529770476959242,3.3369976394161597887,0,0,X'8862dd92ca13f4f0',X'aa3cea1d377a3e281bebd3af5b2be43e44f528e1fac492ff455e3bb4cf293a1f7aa671575a175f6c1c394b2c9c519bafacbec4179fdf42687dab3e8dd22ab953ee550b6c6fcd2b1b0f61d99d5d6ad9b5e5287e708efd54b38862dd92ca13f4f0','');
CREATE TABLE map_cell_rows (
  map_id INTEGER NOT NULL REFERENCES maps (id),
  cell INTEGER NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  speed REAL NOT NULL,
  absorbed INTEGER NOT NULL,
  seconds REAL NOT NULL,
  missed_first INTEGER NOT NULL,
  trajectory_hash BLOB NOT NULL,
  PRIMARY KEY (map_id, cell)
) WITHOUT ROWID;
CREATE TABLE knockout_result_rows (
  knockout_id INTEGER NOT NULL REFERENCES knockouts (id),
  row INTEGER NOT NULL,
  target TEXT NOT NULL CHECK (target IN ('neuron', 'food sensors')),
  neuron INTEGER,
  block INTEGER,
  type TEXT,
  fitness REAL NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  trajectory_hash BLOB NOT NULL,
  PRIMARY KEY (knockout_id, row)
) WITHOUT ROWID;
CREATE TABLE worlds (
  run_id INTEGER PRIMARY KEY REFERENCES runs (id),
  epoch_steps INTEGER NOT NULL CHECK (epoch_steps > 0),
  dt REAL NOT NULL
);
CREATE TABLE world_epochs (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  epoch INTEGER NOT NULL,
  step INTEGER NOT NULL,
  population INTEGER NOT NULL,
  state BLOB NOT NULL,       -- the whole world state (docs/world.md, "Epochs")
  state_hash BLOB NOT NULL,  -- XXH3-128 of state, 16 bytes
  UNIQUE (run_id, epoch)
);
CREATE TABLE world_births (
  organism_id INTEGER PRIMARY KEY REFERENCES organism_rows (id),
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  step INTEGER NOT NULL,
  x REAL NOT NULL,           -- where its body was built (m), and the way it faced (rad)
  y REAL NOT NULL,
  heading REAL NOT NULL,
  energy REAL NOT NULL
);
CREATE TABLE world_deaths (
  organism_id INTEGER PRIMARY KEY REFERENCES organism_rows (id),
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  step INTEGER NOT NULL,
  cause TEXT NOT NULL,       -- starved, old age, stillborn: ..., diverged, implausible: ...
  energy REAL NOT NULL,
  age_steps INTEGER NOT NULL
);
CREATE TABLE world_items (
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  item INTEGER NOT NULL,     -- the food stream's number for it
  step INTEGER NOT NULL,     -- when it appeared
  x REAL NOT NULL,
  y REAL NOT NULL,
  PRIMARY KEY (run_id, item)
) WITHOUT ROWID;
CREATE TABLE world_absorptions (
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  item INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES organism_rows (id),
  step INTEGER NOT NULL,
  energy_after REAL NOT NULL,
  PRIMARY KEY (run_id, item),
  FOREIGN KEY (run_id, item) REFERENCES world_items (run_id, item)
) WITHOUT ROWID;
CREATE TABLE world_census (
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  step INTEGER NOT NULL,
  seconds REAL NOT NULL,
  population INTEGER NOT NULL,
  energy REAL NOT NULL,      -- the population's total
  births INTEGER NOT NULL,   -- since the previous census
  deaths INTEGER NOT NULL,
  absorptions INTEGER NOT NULL,
  items INTEGER NOT NULL,    -- lying on the ground
  PRIMARY KEY (run_id, step)
) WITHOUT ROWID;
CREATE TABLE world_ends (
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  epoch INTEGER NOT NULL,    -- the last epoch stored
  outcome TEXT NOT NULL CHECK (outcome IN ('completed', 'extinct')),
  PRIMARY KEY (run_id, epoch)
) WITHOUT ROWID;
CREATE TABLE rejected_draws (
  run_id INTEGER NOT NULL REFERENCES runs (id),
  generation INTEGER NOT NULL,  -- the generation the draw would have been born into
  slot INTEGER NOT NULL,
  attempt INTEGER NOT NULL,     -- 0: the slot's first draw
  operator TEXT NOT NULL CHECK (operator IN ('random', 'clone', 'crossover', 'graft', 'seeded')),
  parent1 INTEGER,
  parent2 INTEGER,
  reason TEXT NOT NULL,
  PRIMARY KEY (run_id, generation, slot, attempt)
) WITHOUT ROWID;
INSERT INTO rejected_draws VALUES(1,0,0,0,'random',NULL,NULL,'blocks 0 and 3 interpenetrate at birth (depth 0.025031057504205798 m)');
INSERT INTO rejected_draws VALUES(1,0,0,1,'random',NULL,NULL,'blocks 0 and 2 interpenetrate at birth (depth 0.016176781504396026 m)');
INSERT INTO rejected_draws VALUES(1,0,0,2,'random',NULL,NULL,'no path in the network connects a sensor to an effector');
INSERT INTO rejected_draws VALUES(1,0,2,0,'random',NULL,NULL,'blocks 0 and 3 interpenetrate at birth (depth 0.010660581642526645 m)');
INSERT INTO rejected_draws VALUES(1,0,2,1,'random',NULL,NULL,'one block: nothing can move');
INSERT INTO rejected_draws VALUES(1,0,2,2,'random',NULL,NULL,'blocks 5 and 6 interpenetrate at birth (depth 0.11131999567728666 m)');
INSERT INTO rejected_draws VALUES(1,0,2,3,'random',NULL,NULL,'blocks 0 and 2 interpenetrate at birth (depth 0.17973533067957415 m)');
INSERT INTO rejected_draws VALUES(1,0,4,0,'random',NULL,NULL,'blocks 0 and 3 interpenetrate at birth (depth 0.1 m)');
INSERT INTO rejected_draws VALUES(1,0,5,0,'random',NULL,NULL,'blocks 0 and 6 interpenetrate at birth (depth 0.10793014026733078 m)');
INSERT INTO rejected_draws VALUES(1,0,5,1,'random',NULL,NULL,'blocks 1 and 5 interpenetrate at birth (depth 0.04988256307854075 m)');
INSERT INTO rejected_draws VALUES(1,0,5,2,'random',NULL,NULL,'blocks 0 and 5 interpenetrate at birth (depth 0.013253043426828674 m)');
INSERT INTO rejected_draws VALUES(1,0,5,3,'random',NULL,NULL,'blocks 0 and 4 interpenetrate at birth (depth 0.006242534080454276 m)');
INSERT INTO rejected_draws VALUES(1,0,6,0,'random',NULL,NULL,'blocks 0 and 5 interpenetrate at birth (depth 0.03868849730717175 m)');
INSERT INTO rejected_draws VALUES(1,0,6,1,'random',NULL,NULL,'blocks 1 and 2 interpenetrate at birth (depth 0.04056071289981833 m)');
INSERT INTO rejected_draws VALUES(1,0,7,0,'random',NULL,NULL,'one block: nothing can move');
INSERT INTO rejected_draws VALUES(1,0,7,1,'random',NULL,NULL,'blocks 1 and 2 interpenetrate at birth (depth 0.21209998683669443 m)');
INSERT INTO rejected_draws VALUES(1,0,7,2,'random',NULL,NULL,'one block: nothing can move');
INSERT INTO rejected_draws VALUES(1,0,8,0,'random',NULL,NULL,'blocks 1 and 2 interpenetrate at birth (depth 0.3559228593206244 m)');
INSERT INTO rejected_draws VALUES(1,0,8,1,'random',NULL,NULL,'blocks 0 and 2 interpenetrate at birth (depth 0.39826499194706777 m)');
INSERT INTO rejected_draws VALUES(1,0,8,2,'random',NULL,NULL,'blocks 0 and 3 interpenetrate at birth (depth 0.09675265595197681 m)');
INSERT INTO rejected_draws VALUES(1,0,8,3,'random',NULL,NULL,'blocks 2 and 3 interpenetrate at birth (depth 0.6004044294733636 m)');
INSERT INTO rejected_draws VALUES(1,0,8,4,'random',NULL,NULL,'blocks 1 and 7 interpenetrate at birth (depth 0.04206786085799996 m)');
INSERT INTO rejected_draws VALUES(1,0,8,5,'random',NULL,NULL,'blocks 1 and 2 interpenetrate at birth (depth 0.08268547963904418 m)');
INSERT INTO rejected_draws VALUES(1,0,8,6,'random',NULL,NULL,'blocks 0 and 3 interpenetrate at birth (depth 0.13265176670964743 m)');
INSERT INTO rejected_draws VALUES(1,0,8,7,'random',NULL,NULL,'blocks 0 and 5 interpenetrate at birth (depth 0.14578974111157633 m)');
INSERT INTO rejected_draws VALUES(1,0,8,8,'random',NULL,NULL,'blocks 0 and 2 interpenetrate at birth (depth 0.03044635588665185 m)');
INSERT INTO rejected_draws VALUES(1,1,4,0,'crossover',10,4,'blocks 3 and 7 interpenetrate at birth (depth 0.04546741462228493 m)');
INSERT INTO rejected_draws VALUES(1,2,3,0,'crossover',15,14,'blocks 0 and 2 interpenetrate at birth (depth 0.02066027715893845 m)');
INSERT INTO rejected_draws VALUES(1,2,3,1,'graft',15,14,'blocks 0 and 9 interpenetrate at birth (depth 0.03527987771789267 m)');
INSERT INTO rejected_draws VALUES(1,2,6,0,'graft',15,14,'blocks 1 and 3 interpenetrate at birth (depth 0.15231883136191626 m)');
CREATE TABLE assays (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  engine_version INTEGER NOT NULL,
  context_hash TEXT NOT NULL,
  protocol TEXT NOT NULL,       -- directions, seeds, timer, distance, ablation: canonical text
  steers INTEGER NOT NULL CHECK (steers IN (0, 1)),
  p_value REAL NOT NULL,
  report TEXT NOT NULL,         -- the whole result as JSON (forage assay --json)
  UNIQUE (organism_id, engine_version, context_hash, protocol)
);
CREATE TABLE unfinished_jobs (
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  measurement TEXT NOT NULL,  -- which measurement: its kind and settings, canonical text
  job INTEGER NOT NULL,       -- the job's index within the measurement
  job_hash TEXT NOT NULL,     -- the job's input, hashed with the engine version
  result BLOB NOT NULL,       -- the evaluation result as the MPI evaluator sends it, then a
                              -- digest (32 hex digits) of job_hash and those bytes
  PRIMARY KEY (organism_id, measurement, job)
) WITHOUT ROWID;
CREATE TRIGGER experiments_append_only_update BEFORE UPDATE ON experiments BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiments'); END;
CREATE TRIGGER experiments_append_only_delete BEFORE DELETE ON experiments BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiments'); END;
CREATE TRIGGER runs_append_only_update BEFORE UPDATE ON runs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: runs'); END;
CREATE TRIGGER runs_append_only_delete BEFORE DELETE ON runs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: runs'); END;
CREATE TRIGGER generations_append_only_update BEFORE UPDATE ON generations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: generations'); END;
CREATE TRIGGER generations_append_only_delete BEFORE DELETE ON generations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: generations'); END;
CREATE TRIGGER population_append_only_update BEFORE UPDATE ON population BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: population'); END;
CREATE TRIGGER population_append_only_delete BEFORE DELETE ON population BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: population'); END;
CREATE TRIGGER selections_append_only_update BEFORE UPDATE ON selections BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: selections'); END;
CREATE TRIGGER selections_append_only_delete BEFORE DELETE ON selections BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: selections'); END;
CREATE TRIGGER run_ends_append_only_update BEFORE UPDATE ON run_ends BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: run_ends'); END;
CREATE TRIGGER run_ends_append_only_delete BEFORE DELETE ON run_ends BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: run_ends'); END;
CREATE TRIGGER seals_append_only_update BEFORE UPDATE ON seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: seals'); END;
CREATE TRIGGER seals_append_only_delete BEFORE DELETE ON seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: seals'); END;
CREATE TRIGGER key_candidates_append_only_update BEFORE UPDATE ON key_candidates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_candidates'); END;
CREATE TRIGGER key_candidates_append_only_delete BEFORE DELETE ON key_candidates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_candidates'); END;
CREATE TRIGGER key_organisms_append_only_update BEFORE UPDATE ON key_organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_organisms'); END;
CREATE TRIGGER key_organisms_append_only_delete BEFORE DELETE ON key_organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_organisms'); END;
CREATE TRIGGER maps_append_only_update BEFORE UPDATE ON maps BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: maps'); END;
CREATE TRIGGER maps_append_only_delete BEFORE DELETE ON maps BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: maps'); END;
CREATE TRIGGER profiles_append_only_update BEFORE UPDATE ON profiles BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profiles'); END;
CREATE TRIGGER profiles_append_only_delete BEFORE DELETE ON profiles BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profiles'); END;
CREATE TRIGGER profile_trials_append_only_update BEFORE UPDATE ON profile_trials BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profile_trials'); END;
CREATE TRIGGER profile_trials_append_only_delete BEFORE DELETE ON profile_trials BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profile_trials'); END;
CREATE TRIGGER profile_rates_append_only_update BEFORE UPDATE ON profile_rates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profile_rates'); END;
CREATE TRIGGER profile_rates_append_only_delete BEFORE DELETE ON profile_rates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profile_rates'); END;
CREATE TRIGGER record_seals_append_only_update BEFORE UPDATE ON record_seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: record_seals'); END;
CREATE TRIGGER record_seals_append_only_delete BEFORE DELETE ON record_seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: record_seals'); END;
CREATE TRIGGER knockouts_append_only_update BEFORE UPDATE ON knockouts BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockouts'); END;
CREATE TRIGGER knockouts_append_only_delete BEFORE DELETE ON knockouts BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockouts'); END;
CREATE TRIGGER experiment_plugins_append_only_update BEFORE UPDATE ON experiment_plugins BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiment_plugins'); END;
CREATE TRIGGER experiment_plugins_append_only_delete BEFORE DELETE ON experiment_plugins BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiment_plugins'); END;
CREATE TRIGGER executions_append_only_update BEFORE UPDATE ON executions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: executions'); END;
CREATE TRIGGER executions_append_only_delete BEFORE DELETE ON executions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: executions'); END;
CREATE INDEX organisms_by_parent1 ON organism_rows (parent1);
CREATE INDEX organisms_by_run ON organism_rows (run_id, birth_generation);
CREATE INDEX mutation_values_by_start ON mutation_values (run_id, substr(value, 1, 24));
CREATE VIEW genomes AS
SELECT id, lower(hex(hash)) AS hash, size, reference1, reference2, reads,
       length(data) AS stored_size
FROM genome_rows;
CREATE VIEW organisms AS
SELECT o.id, o.run_id, o.birth_generation, o.birth_slot, lower(hex(g.hash)) AS genome_hash,
       CASE o.operator WHEN 0 THEN 'random' WHEN 1 THEN 'clone' WHEN 2 THEN 'crossover'
                       WHEN 3 THEN 'graft' WHEN 4 THEN 'seeded' END AS operator,
       o.parent1, o.parent2, o.rng_seed, o.rng_purpose, o.rng_run, o.rng_generation, o.rng_slot
FROM organism_rows o LEFT JOIN genome_rows g ON g.id = o.genome_id;
CREATE VIEW mutations AS
SELECT m.organism_id, m.ordinal, s.phase, s.site, s.kind,
       COALESCE(m.old_value, (SELECT v.value FROM mutation_values v WHERE v.id = m.old_value_id))
         AS old_value,
       m.new_value
FROM mutation_rows m JOIN organism_rows o ON o.id = m.organism_id
JOIN mutation_sites s ON s.run_id = o.run_id AND s.id = m.site_id;
CREATE VIEW evaluations AS
SELECT run_id, generation, organism_id, food_seed, valid, invalid_reason, fitness, fitness_bits,
       foods_absorbed, lower(hex(trajectory_hash)) AS trajectory_hash, engine_version
FROM evaluation_rows;
CREATE VIEW simulations AS
SELECT s.run_id, s.generation, s.organism_id, s.sim, s.direction, s.foods, s.foods_absorbed,
       s.steps, s.w_l, s.w_s, s.w_r, s.w, s.log_w,
       CASE s.outcome WHEN 0 THEN 'completed' WHEN 1 THEN 'diverged' WHEN 2 THEN 'implausible'
       END AS outcome,
       s.diverged_at_step, lower(hex(s.trajectory_hash)) AS trajectory_hash,
       (WITH RECURSIVE c (k, list) AS (
          SELECT 0, ''
          UNION ALL
          SELECT k + 1, list || CASE WHEN k > 0 THEN ', ' ELSE '' END || '"' ||
                        lower(hex(substr(s.checkpoints, 8 * k + 1, 8))) || '"'
          FROM c WHERE k < length(s.checkpoints) / 8)
        SELECT '[' || list || ']' FROM c ORDER BY k DESC LIMIT 1) AS checkpoints,
       s.end_reason
FROM simulation_rows s;
CREATE VIEW map_cells AS
SELECT map_id, cell, x, y, speed, absorbed, seconds, missed_first,
       lower(hex(trajectory_hash)) AS trajectory_hash
FROM map_cell_rows;
CREATE VIEW knockout_results AS
SELECT knockout_id, row, target, neuron, block, type, fitness, foods_absorbed,
       lower(hex(trajectory_hash)) AS trajectory_hash
FROM knockout_result_rows;
CREATE TRIGGER organisms_insert INSTEAD OF INSERT ON organisms BEGIN
  INSERT INTO organism_rows VALUES (
    NEW.id, NEW.run_id, NEW.birth_generation, NEW.birth_slot,
    (SELECT id FROM genome_rows WHERE hash = forage_unhex(NEW.genome_hash)),
    CASE NEW.operator WHEN 'random' THEN 0 WHEN 'clone' THEN 1 WHEN 'crossover' THEN 2
                      WHEN 'graft' THEN 3 WHEN 'seeded' THEN 4 END,
    NEW.parent1, NEW.parent2, NEW.rng_seed, NEW.rng_purpose, NEW.rng_run, NEW.rng_generation,
    NEW.rng_slot);
END;
CREATE TRIGGER mutations_insert INSTEAD OF INSERT ON mutations BEGIN
  SELECT RAISE(ABORT, 'mutations: no such organism')
  WHERE NOT EXISTS (SELECT 1 FROM organism_rows WHERE id = NEW.organism_id);
  INSERT INTO mutation_sites (run_id, id, phase, site, kind)
  SELECT o.run_id,
         1 + COALESCE((SELECT MAX(id) FROM mutation_sites WHERE run_id = o.run_id), 0),
         NEW.phase, NEW.site, NEW.kind
  FROM organism_rows o
  WHERE o.id = NEW.organism_id AND NOT EXISTS (
    SELECT 1 FROM mutation_sites s WHERE s.run_id = o.run_id AND s.phase = NEW.phase
                                     AND s.site = NEW.site AND s.kind = NEW.kind);
  INSERT INTO mutation_values (id, run_id, value)
  SELECT 1 + COALESCE((SELECT MAX(id) FROM mutation_values
                       WHERE id > o.run_id * 4294967296 AND id < (o.run_id + 1) * 4294967296),
                      o.run_id * 4294967296),
         o.run_id, NEW.old_value
  FROM organism_rows o
  WHERE o.id = NEW.organism_id AND length(NEW.old_value) >= 32 AND NOT EXISTS (
    SELECT 1 FROM mutation_values v
    WHERE v.run_id = o.run_id AND substr(v.value, 1, 24) = substr(NEW.old_value, 1, 24)
      AND +v.value = NEW.old_value);
  INSERT INTO mutation_rows
  SELECT NEW.organism_id, NEW.ordinal,
         (SELECT s.id FROM mutation_sites s WHERE s.run_id = o.run_id AND s.phase = NEW.phase
                                              AND s.site = NEW.site AND s.kind = NEW.kind),
         CASE WHEN length(NEW.old_value) >= 32 THEN NULL ELSE NEW.old_value END,
         (SELECT v.id FROM mutation_values v
          WHERE length(NEW.old_value) >= 32 AND v.run_id = o.run_id
            AND substr(v.value, 1, 24) = substr(NEW.old_value, 1, 24) AND +v.value = NEW.old_value),
         NEW.new_value
  FROM organism_rows o WHERE o.id = NEW.organism_id;
END;
CREATE TRIGGER evaluations_insert INSTEAD OF INSERT ON evaluations BEGIN
  INSERT INTO evaluation_rows VALUES (
    NEW.run_id, NEW.generation, NEW.organism_id, NEW.food_seed, NEW.valid, NEW.invalid_reason,
    NEW.fitness, NEW.fitness_bits, NEW.foods_absorbed, forage_unhex(NEW.trajectory_hash),
    NEW.engine_version);
END;
CREATE TRIGGER simulations_insert INSTEAD OF INSERT ON simulations BEGIN
  INSERT INTO simulation_rows VALUES (
    NEW.run_id, NEW.generation, NEW.organism_id, NEW.sim, NEW.direction, NEW.foods,
    NEW.foods_absorbed, NEW.steps, NEW.w_l, NEW.w_s, NEW.w_r, NEW.w, NEW.log_w,
    CASE NEW.outcome WHEN 'completed' THEN 0 WHEN 'diverged' THEN 1 WHEN 'implausible' THEN 2 END,
    NEW.diverged_at_step, forage_unhex(NEW.trajectory_hash),
    forage_unhex(replace(replace(replace(replace(NEW.checkpoints, '[', ''), ']', ''), '"', ''),
                         ', ', '')),
    NEW.end_reason);
END;
CREATE TRIGGER map_cells_insert INSTEAD OF INSERT ON map_cells BEGIN
  INSERT INTO map_cell_rows VALUES (
    NEW.map_id, NEW.cell, NEW.x, NEW.y, NEW.speed, NEW.absorbed, NEW.seconds, NEW.missed_first,
    forage_unhex(NEW.trajectory_hash));
END;
CREATE TRIGGER knockout_results_insert INSTEAD OF INSERT ON knockout_results BEGIN
  INSERT INTO knockout_result_rows VALUES (
    NEW.knockout_id, NEW.row, NEW.target, NEW.neuron, NEW.block, NEW.type, NEW.fitness,
    NEW.foods_absorbed, forage_unhex(NEW.trajectory_hash));
END;
CREATE INDEX evaluations_by_organism ON evaluation_rows (organism_id);
CREATE TRIGGER genome_rows_append_only_update BEFORE UPDATE ON genome_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER genome_rows_append_only_delete BEFORE DELETE ON genome_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER organism_rows_append_only_update BEFORE UPDATE ON organism_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER organism_rows_append_only_delete BEFORE DELETE ON organism_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER mutation_values_append_only_update BEFORE UPDATE ON mutation_values BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_values_append_only_delete BEFORE DELETE ON mutation_values BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_sites_append_only_update BEFORE UPDATE ON mutation_sites BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_sites_append_only_delete BEFORE DELETE ON mutation_sites BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_rows_append_only_update BEFORE UPDATE ON mutation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_rows_append_only_delete BEFORE DELETE ON mutation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER evaluation_rows_append_only_update BEFORE UPDATE ON evaluation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER evaluation_rows_append_only_delete BEFORE DELETE ON evaluation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER simulation_rows_append_only_update BEFORE UPDATE ON simulation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER simulation_rows_append_only_delete BEFORE DELETE ON simulation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER map_cell_rows_append_only_update BEFORE UPDATE ON map_cell_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER map_cell_rows_append_only_delete BEFORE DELETE ON map_cell_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER knockout_result_rows_append_only_update BEFORE UPDATE ON knockout_result_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE TRIGGER knockout_result_rows_append_only_delete BEFORE DELETE ON knockout_result_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE TRIGGER genomes_append_only_insert INSTEAD OF INSERT ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER genomes_append_only_update INSTEAD OF UPDATE ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER genomes_append_only_delete INSTEAD OF DELETE ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER organisms_append_only_update INSTEAD OF UPDATE ON organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER organisms_append_only_delete INSTEAD OF DELETE ON organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER mutations_append_only_update INSTEAD OF UPDATE ON mutations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutations_append_only_delete INSTEAD OF DELETE ON mutations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER evaluations_append_only_update INSTEAD OF UPDATE ON evaluations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER evaluations_append_only_delete INSTEAD OF DELETE ON evaluations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER simulations_append_only_update INSTEAD OF UPDATE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER simulations_append_only_delete INSTEAD OF DELETE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER map_cells_append_only_update INSTEAD OF UPDATE ON map_cells BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER map_cells_append_only_delete INSTEAD OF DELETE ON map_cells BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER knockout_results_append_only_update INSTEAD OF UPDATE ON knockout_results BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE TRIGGER knockout_results_append_only_delete INSTEAD OF DELETE ON knockout_results BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE VIEW fitness_history AS
WITH ranked AS (
  SELECT run_id, generation, fitness, foods_absorbed,
         ROW_NUMBER() OVER (PARTITION BY run_id, generation ORDER BY fitness) AS rank,
         COUNT(*) OVER (PARTITION BY run_id, generation) AS n
  FROM evaluations
)
SELECT run_id, generation, MAX(fitness) AS best, AVG(fitness) AS mean,
       AVG(CASE WHEN rank IN ((n + 1) / 2, (n + 2) / 2) THEN fitness END) AS median,
       MAX(foods_absorbed) AS max_foods_absorbed, n AS organisms
FROM ranked
GROUP BY run_id, generation;
CREATE VIEW organism_summary AS
SELECT o.id, o.run_id, o.birth_generation, o.operator, o.parent1, o.parent2, o.genome_hash,
       (SELECT COUNT(*) FROM mutations m WHERE m.organism_id = o.id AND m.phase = 'mutation') AS mutations,
       (SELECT COUNT(*) FROM evaluations e WHERE e.organism_id = o.id) AS evaluations,
       (SELECT MAX(e.fitness) FROM evaluations e WHERE e.organism_id = o.id) AS best_fitness,
       (SELECT MAX(e.foods_absorbed) FROM evaluations e WHERE e.organism_id = o.id) AS max_foods_absorbed
FROM organisms o;
CREATE VIEW line_of_descent AS
WITH RECURSIVE descent (organism_id, ancestor_id, depth) AS (
  SELECT id, id, 0 FROM organisms
  UNION ALL
  SELECT d.organism_id, o.parent1, d.depth + 1
  FROM descent d JOIN organisms o ON o.id = d.ancestor_id
  WHERE o.parent1 IS NOT NULL
)
SELECT organism_id, ancestor_id, depth FROM descent;
CREATE INDEX world_births_by_step ON world_births (run_id, step);
CREATE INDEX world_deaths_by_step ON world_deaths (run_id, step);
CREATE TRIGGER worlds_append_only_update BEFORE UPDATE ON worlds BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: worlds'); END;
CREATE TRIGGER worlds_append_only_delete BEFORE DELETE ON worlds BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: worlds'); END;
CREATE TRIGGER world_epochs_append_only_update BEFORE UPDATE ON world_epochs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_epochs'); END;
CREATE TRIGGER world_epochs_append_only_delete BEFORE DELETE ON world_epochs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_epochs'); END;
CREATE TRIGGER world_births_append_only_update BEFORE UPDATE ON world_births BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_births'); END;
CREATE TRIGGER world_births_append_only_delete BEFORE DELETE ON world_births BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_births'); END;
CREATE TRIGGER world_deaths_append_only_update BEFORE UPDATE ON world_deaths BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_deaths'); END;
CREATE TRIGGER world_deaths_append_only_delete BEFORE DELETE ON world_deaths BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_deaths'); END;
CREATE TRIGGER world_items_append_only_update BEFORE UPDATE ON world_items BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_items'); END;
CREATE TRIGGER world_items_append_only_delete BEFORE DELETE ON world_items BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_items'); END;
CREATE TRIGGER world_absorptions_append_only_update BEFORE UPDATE ON world_absorptions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_absorptions'); END;
CREATE TRIGGER world_absorptions_append_only_delete BEFORE DELETE ON world_absorptions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_absorptions'); END;
CREATE TRIGGER world_census_append_only_update BEFORE UPDATE ON world_census BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_census'); END;
CREATE TRIGGER world_census_append_only_delete BEFORE DELETE ON world_census BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_census'); END;
CREATE TRIGGER world_ends_append_only_update BEFORE UPDATE ON world_ends BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_ends'); END;
CREATE TRIGGER world_ends_append_only_delete BEFORE DELETE ON world_ends BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_ends'); END;
CREATE TRIGGER rejected_draws_append_only_update BEFORE UPDATE ON rejected_draws BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: rejected_draws'); END;
CREATE TRIGGER rejected_draws_append_only_delete BEFORE DELETE ON rejected_draws BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: rejected_draws'); END;
CREATE TRIGGER assays_append_only_update BEFORE UPDATE ON assays BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: assays'); END;
CREATE TRIGGER assays_append_only_delete BEFORE DELETE ON assays BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: assays'); END;
COMMIT;
