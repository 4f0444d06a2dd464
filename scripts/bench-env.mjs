// The environment of the processes a benchmark times: the caller's, less what would change the
// measurement. NODE_EXTRA_CA_CERTS makes Node read a file of certificates before any script
// (it is set behind TLS-inspecting proxies, as on the bench's machine: 86 ms a start instead of
// 50); GLIBC_TUNABLES, set, turns off the native CLI's 2 MB pages (docs/cli.md, "Memory pages").
export function benchEnv(overrides = {}) {
  const env = { ...process.env, ...overrides };
  if (!('NODE_EXTRA_CA_CERTS' in overrides)) delete env.NODE_EXTRA_CA_CERTS;
  if (!('GLIBC_TUNABLES' in overrides)) delete env.GLIBC_TUNABLES;
  return env;
}
