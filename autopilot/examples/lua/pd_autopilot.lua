-- A heading autopilot in Lua (Lua 5.2 with Debian's liblcm-lua), swapped in for shipsim-autopilot:
--   scripts/shipsim-launch --autopilot autopilot/examples/lua/shipsim-autopilot-lua
-- It speaks the protocol of docs/PROTOCOL.md ("What a swapped autopilot must do"): it answers
-- every SHIPSIM_STATE with one SHIPSIM_RUDDER_CMD of the same utime and seq, the same answer again
-- for a re-sent state, and exits on the final SHIPSIM_EVENT.
--
-- The law is the paper's PD law (eq. 15) as shipsim-autopilot computes it,
--   delta_c = -kp wrap(psi - psi_ref) - kd psi',  psi' = (sin(phi) q + cos(phi) r) / cos(theta),
-- with kp, kd and psi_ref read from the scenario ($SHIPSIM_CONFIG, then the overrides in
-- $SHIPSIM_SETS), so the ship follows the same trajectory as with the built-in pd law.
-- The types come from `lcm-gen -l` of lcmtypes/ (the wrapper generates them; LUA_PATH finds them).

local lcm = require('lcm')
local shipsim = require('shipsim')

local prog = 'pd_autopilot.lua'
local function fail(msg, status)
  io.stderr:write(prog .. ': ' .. msg .. '\n')
  os.exit(status or 2)
end

-- The scenario keys this law reads, with the schema's defaults (common/config.cpp).
local keys = {
  ['autopilot.kp'] = '1.0', ['autopilot.kd'] = '1.0', ['autopilot.heading_deg'] = '',
  ['initial.heading_deg'] = '0',
}

local function trim(s) return (s:gsub('^%s+', ''):gsub('%s+$', '')) end

-- INI as common/config.cpp reads it: [section], key = value, # or ; comments, " #" inline comments.
local function read_ini(path)
  local f = io.open(path, 'r')
  if not f then fail(path .. ': cannot open the scenario file') end
  local section = ''
  for line in f:lines() do
    local t = trim(line)
    if t ~= '' and not t:match('^[#;]') then
      local sec = t:match('^%[(.*)%]$')
      if sec then
        section = trim(sec)
      else
        local k, v = t:match('^([^=]+)=(.*)$')
        if k then
          v = v:gsub('%s#.*$', '')
          local key = section .. '.' .. trim(k)
          if keys[key] ~= nil then keys[key] = trim(v) end
        end
      end
    end
  end
  f:close()
end

local config = os.getenv('SHIPSIM_CONFIG')
if config and config ~= '' then read_ini(config) end
for item in (os.getenv('SHIPSIM_SETS') or ''):gmatch('%S+') do
  local k, v = item:match('^([^=]+)=(.*)$')
  if k and keys[trim(k)] ~= nil then keys[trim(k)] = trim(v) end
end

local function number(key)
  local v = tonumber(keys[key])
  if not v or v ~= v or v == math.huge or v == -math.huge then
    fail((config or '--set') .. ': ' .. key .. " = '" .. keys[key] .. "': expected a number")
  end
  return v
end

local kp, kd = number('autopilot.kp'), number('autopilot.kd')
local heading = keys['autopilot.heading_deg'] ~= '' and number('autopilot.heading_deg')
    or number('initial.heading_deg')
local psi_ref = heading * math.pi / 180.0
local name = string.format('%s pd kp=%g kd=%g (Lua)', prog, kp, kd)
-- Options: --name NAME (what the log records as the answering autopilot).
local i = 1
while i <= #arg do
  if arg[i] == '--name' and arg[i + 1] then
    name = arg[i + 1]
    i = i + 2
  else
    fail("unknown option '" .. arg[i] .. "' (allowed: --name NAME)")
  end
end

local two_pi = 6.283185307179586476925
local function wrap(a)  -- to (-pi, pi], as shipsim::wrap_angle
  a = math.fmod(a + math.pi, two_pi)
  if a <= 0 then a = a + two_pi end
  return a - math.pi
end

local url = os.getenv('SHIPSIM_LCM_URL')
if not url or url == '' then fail('SHIPSIM_LCM_URL is not set (the launcher sets it)') end
local lc = lcm.lcm.new(url)

local last = nil  -- the last answer, for a re-sent state
local done = false
local rejected = 0

lc:subscribe('SHIPSIM_STATE', function(_, data)
  local ok, s = pcall(shipsim.ship_state_t.decode, data)
  if not ok then rejected = rejected + 1 return end
  if last and last.seq == s.seq and last.utime == s.utime then
    lc:publish('SHIPSIM_RUDDER_CMD', last:encode())
    return
  end
  local phi, theta, psi = s.eta[4], s.eta[5], s.eta[6]
  local q, r = s.nu[5], s.nu[6]
  local psi_dot = (math.sin(phi) * q + math.cos(phi) * r) / math.cos(theta)
  local delta = -kp * wrap(psi - psi_ref) - kd * psi_dot
  if delta ~= delta or delta == math.huge or delta == -math.huge then
    rejected = rejected + 1
    return
  end
  local cmd = shipsim.rudder_cmd_t:new()
  cmd.utime = s.utime
  cmd.seq = s.seq
  cmd.rudder_cmd_rad = delta
  cmd.heading_ref_rad = psi_ref
  cmd.autopilot = name
  lc:publish('SHIPSIM_RUDDER_CMD', cmd:encode())
  last = cmd
end)

lc:subscribe('SHIPSIM_EVENT', function(_, data)
  local ok, e = pcall(shipsim.event_t.decode, data)
  if ok and e.ends_run ~= 0 then done = true end
end)

while not done do lc:timedhandle(1.0) end
if rejected > 0 then
  io.stderr:write(prog .. ': warning: rejected ' .. rejected .. ' malformed messages\n')
end
